// SPDX-License-Identifier: GPL-3.0-or-later
#include "Wedge.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

namespace ags
{
namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

Kernel::Point_2 ToCgal(Point2 p)
{
  return { p.x, p.y };
}
}

bool LeftTurn(Point2 a, Point2 b, Point2 c)
{
  return CGAL::orientation(ToCgal(a), ToCgal(b), ToCgal(c)) == CGAL::LEFT_TURN;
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
  const auto o = ToCgal(apex);
  const auto p = ToCgal(a);
  const auto q = ToCgal(b);
  // Collinear by the orientation predicate, which has a static (cheap) filter in this
  // kernel where CGAL::collinear has not.
  return CGAL::orientation(o, p, q) == CGAL::COLLINEAR && CGAL::angle(p, o, q) == CGAL::ACUTE;
}

bool InsideWedge(Point2 apex, Point2 from, Point2 to, Point2 d)
{
  const auto o = ToCgal(apex);
  const auto f = ToCgal(from);
  const auto t = ToCgal(to);
  const auto x = ToCgal(d);
  const CGAL::Orientation turn = CGAL::orientation(o, f, t);
  const bool afterFrom = CGAL::orientation(o, f, x) == CGAL::LEFT_TURN;
  const bool beforeTo = CGAL::orientation(o, x, t) == CGAL::LEFT_TURN;
  if (turn == CGAL::LEFT_TURN)
  {
    return afterFrom && beforeTo;
  }
  if (turn == CGAL::RIGHT_TURN)
  {
    return afterFrom || beforeTo;
  }
  // A straight angle (the half-plane left of the ray to `from`), or a spike back along
  // that ray (everything but the ray).
  return CGAL::angle(f, o, t) == CGAL::OBTUSE ? afterFrom : !SameRay(apex, from, d);
}

bool WedgesOverlap(Point2 apex, Point2 from1, Point2 to1, Point2 from2, Point2 to2)
{
  return SameRay(apex, from1, from2) || InsideWedge(apex, from1, to1, from2) ||
    InsideWedge(apex, from2, to2, from1);
}

} // namespace ags
