// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file ExactWedge.h
 * @brief The wedge tests of Wedge.h on CGAL points, inline, for the core's .cxx files that
 * already use CGAL in their hot loops (a private header: CGAL stays out of public ones).
 */
#ifndef ags_ExactWedge_h
#define ags_ExactWedge_h

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

namespace ags
{
namespace exact
{
using Point = CGAL::Exact_predicates_inexact_constructions_kernel::Point_2;

inline bool SameRay(const Point& apex, const Point& a, const Point& b)
{
  // Collinear by the orientation predicate, which has a static (cheap) filter in this
  // kernel where CGAL::collinear has not.
  return CGAL::orientation(apex, a, b) == CGAL::COLLINEAR && CGAL::angle(a, apex, b) == CGAL::ACUTE;
}

inline bool InsideWedge(const Point& apex, const Point& from, const Point& to, const Point& d)
{
  const CGAL::Orientation turn = CGAL::orientation(apex, from, to);
  const bool afterFrom = CGAL::orientation(apex, from, d) == CGAL::LEFT_TURN;
  const bool beforeTo = CGAL::orientation(apex, d, to) == CGAL::LEFT_TURN;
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
  return CGAL::angle(from, apex, to) == CGAL::OBTUSE ? afterFrom : !SameRay(apex, from, d);
}

inline bool WedgesOverlap(const Point& apex, const Point& from1, const Point& to1,
  const Point& from2, const Point& to2)
{
  return SameRay(apex, from1, from2) || InsideWedge(apex, from1, to1, from2) ||
    InsideWedge(apex, from2, to2, from1);
}

} // namespace exact
} // namespace ags

#endif
