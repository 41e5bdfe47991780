// SPDX-License-Identifier: GPL-3.0-or-later
#include "Wedge.h"

#include "ExactWedge.h"

namespace ags
{
namespace
{
exact::Point ToCgal(Point2 p)
{
  return { p.x, p.y };
}
}

bool LeftTurn(Point2 a, Point2 b, Point2 c)
{
  return CGAL::orientation(ToCgal(a), ToCgal(b), ToCgal(c)) == CGAL::LEFT_TURN;
}

int SideOfLine(Point2 a, Point2 b, Point2 c)
{
  return static_cast<int>(CGAL::orientation(ToCgal(a), ToCgal(b), ToCgal(c)));
}

bool RayMeetsSegment(Point2 origin, Point2 through, Point2 a, Point2 b)
{
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  return CGAL::do_intersect(
    Kernel::Ray_2(ToCgal(origin), ToCgal(through)), Kernel::Segment_2(ToCgal(a), ToCgal(b)));
}

bool CounterClockwiseBefore(Point2 apex, Point2 a, Point2 b)
{
  // The half-turn [0°, 180°) first, then [180°, 360°); within one, by orientation.
  auto lowerHalf = [&](Point2 p) { return p.y < apex.y || (p.y == apex.y && p.x < apex.x); };
  const bool aLower = lowerHalf(a);
  const bool bLower = lowerHalf(b);
  if (aLower != bLower)
  {
    return bLower;
  }
  return LeftTurn(apex, a, b);
}

bool SameRay(Point2 apex, Point2 a, Point2 b)
{
  return exact::SameRay(ToCgal(apex), ToCgal(a), ToCgal(b));
}

bool InsideWedge(Point2 apex, Point2 from, Point2 to, Point2 d)
{
  return exact::InsideWedge(ToCgal(apex), ToCgal(from), ToCgal(to), ToCgal(d));
}

bool WedgesOverlap(Point2 apex, Point2 from1, Point2 to1, Point2 from2, Point2 to2)
{
  return exact::WedgesOverlap(ToCgal(apex), ToCgal(from1), ToCgal(to1), ToCgal(from2), ToCgal(to2));
}

} // namespace ags
