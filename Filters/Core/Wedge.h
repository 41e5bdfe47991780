// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file Wedge.h
 * @brief Exact tests on directions around a point and on the open wedge at a polygon vertex
 * (CGAL Epick predicates): the angle turning counter-clockwise from the ray to one point to
 * the ray to another; the side of a line a point is on, and what a ray meets.
 */
#ifndef ags_Wedge_h
#define ags_Wedge_h

#include "Geometry.h"

namespace ags
{

/// Whether a, b, c turn left (counter-clockwise), exactly.
bool LeftTurn(Point2 a, Point2 b, Point2 c);

/// The side of the line from a through b that c lies on, exactly: 1 left, -1 right, 0 on it.
int SideOfLine(Point2 a, Point2 b, Point2 c);

/// Whether the ray from `origin` through `through` meets the closed segment [a, b], exactly.
bool RayMeetsSegment(Point2 origin, Point2 through, Point2 a, Point2 b);

/// Whether the ray from `apex` through `a` comes before the ray through `b` counter-clockwise
/// from the direction +x (included), exactly: a strict weak order of the directions around
/// `apex`.
bool CounterClockwiseBefore(Point2 apex, Point2 a, Point2 b);

/// Whether the ray from `apex` through `d` lies strictly inside the open wedge turning
/// counter-clockwise from the ray through `from` to the ray through `to` (a full turn, but
/// for the ray itself, when the two rays coincide).
bool InsideWedge(Point2 apex, Point2 from, Point2 to, Point2 d);

/// Whether the rays from `apex` through `a` and through `b` coincide.
bool SameRay(Point2 apex, Point2 a, Point2 b);

/// Whether two open wedges at one apex overlap: one's first ray lies inside the other, or
/// their first rays coincide.
bool WedgesOverlap(Point2 apex, Point2 from1, Point2 to1, Point2 from2, Point2 to2);

} // namespace ags

#endif
