// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file MovedBoundary.h
 * @brief The virtual edges beside the boundary points stage 4 moves onto the input
 * boundary: stage 1–3 put a boundary point on a chord of the input's arcs, stage 4 puts it
 * on the arc, up to the chord's deviation away, and a split line that ran beside the point
 * must keep to its side.
 */
#ifndef ags_MovedBoundary_h
#define ags_MovedBoundary_h

#include "Geometry.h"

#include <cstddef>
#include <vector>

namespace ags
{

/// A point moved onto the input boundary: its index among the points, and where it was.
struct MovedPoint
{
  std::size_t point;
  Point2 from;
};

/// Bends each virtual edge segment (one that two cycles share, or one cycle walks twice)
/// that a moved point crossed, or came nearer to than it moved, away from its middle: a new
/// point on the segment at the foot of the point's old place, moved by as much, so that the
/// segment keeps its clearance there (a split line 0.010 beside a hole's vertex that moved
/// 0.021 onto the hole's arc crossed it, and its virtual face was no simple polygon). A
/// moved point within its move of the segment's ends bends nothing. The new points follow
/// the existing ones in `points` and lie in the cycles between the segment's ends; returns
/// how many there are.
std::size_t BendSharedSegmentsBesideMovedPoints(std::vector<Point2>& points,
  std::vector<std::vector<std::size_t>>& cycles, const std::vector<MovedPoint>& moved);

} // namespace ags

#endif
