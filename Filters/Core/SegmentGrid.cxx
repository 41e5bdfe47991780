// SPDX-License-Identifier: GPL-3.0-or-later
#include "SegmentGrid.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>

#include <algorithm>
#include <cmath>

namespace ags
{
namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

Kernel::Segment_2 ToCgal(const Segment2& s)
{
  return { Kernel::Point_2(s.a.x, s.a.y), Kernel::Point_2(s.b.x, s.b.y) };
}

} // namespace

SegmentGrid::SegmentGrid(std::vector<Segment2> segments)
  : Segments(std::move(segments))
  , OwnScratch(*this)
{
  const std::size_t n = std::max<std::size_t>(this->Segments.size(), 1);
  Point2 low{ HUGE_VAL, HUGE_VAL };
  Point2 high{ -HUGE_VAL, -HUGE_VAL };
  double lengthSum = 0.0;
  this->Boxes.reserve(this->Segments.size());
  for (const Segment2& s : this->Segments)
  {
    const Segment2 box = BoxOf(s);
    this->Boxes.push_back(box);
    low = { std::min(low.x, box.a.x), std::min(low.y, box.a.y) };
    high = { std::max(high.x, box.b.x), std::max(high.y, box.b.y) };
    lengthSum += Length(s.b - s.a);
  }
  if (this->Segments.empty())
  {
    low = high = { 0.0, 0.0 };
  }
  this->Low = low;
  const double width = std::max(high.x - this->Low.x, 0.0);
  const double height = std::max(high.y - this->Low.y, 0.0);
  // About one segment per cell, cells no smaller than the mean segment.
  const double byCount = std::sqrt(std::max(width * height, 1e-300) / static_cast<double>(n));
  this->CellSize = std::max({ byCount, lengthSum / static_cast<double>(n),
    1e-12 * std::max({ width, height, 1e-300 }) });
  // At most 4n cells along each axis.
  const double cap = 4.0 * static_cast<double>(n);
  this->CellSize = std::max({ this->CellSize, width / cap, height / cap });
  this->NX = static_cast<std::size_t>(width / this->CellSize) + 1;
  this->NY = static_cast<std::size_t>(height / this->CellSize) + 1;

  // Each segment's columns and rows, found once for the two passes (count, fill) into one
  // flat array: no per-cell vectors. (At most 4n + 1 along an axis: 32 bits, as the
  // segments' indices.)
  struct CellSpan
  {
    std::uint32_t x0;
    std::uint32_t x1;
    std::uint32_t y0;
    std::uint32_t y1;
  };
  std::vector<CellSpan> spans;
  spans.reserve(this->Boxes.size());
  for (const Segment2& box : this->Boxes)
  {
    spans.push_back({ static_cast<std::uint32_t>(this->Column(box.a.x)),
      static_cast<std::uint32_t>(this->Column(box.b.x)), static_cast<std::uint32_t>(this->Row(box.a.y)),
      static_cast<std::uint32_t>(this->Row(box.b.y)) });
  }
  std::vector<std::size_t> counts(this->NX * this->NY + 1, 0);
  auto forCells = [this](const CellSpan& span, auto&& visit) {
    for (std::size_t y = span.y0; y <= span.y1; ++y)
    {
      for (std::size_t x = span.x0; x <= span.x1; ++x)
      {
        visit(this->CellIndex(x, y), x == span.x0, y == span.y0);
      }
    }
  };
  for (const CellSpan& span : spans)
  {
    forCells(span, [&](std::size_t c, bool, bool) { ++counts[c + 1]; });
  }
  for (std::size_t c = 1; c < counts.size(); ++c)
  {
    counts[c] += counts[c - 1];
  }
  this->CellStart = counts;
  this->Entries.resize(counts.back());
  for (std::size_t i = 0; i < spans.size(); ++i)
  {
    forCells(spans[i], [&](std::size_t c, bool firstColumn, bool firstRow) {
      this->Entries[counts[c]++] = { static_cast<std::uint32_t>(i), firstColumn, firstRow };
    });
  }
}

bool SegmentsMeet(const Segment2& s, const Segment2& t)
{
  const bool pointS = s.a.x == s.b.x && s.a.y == s.b.y;
  const bool pointT = t.a.x == t.b.x && t.a.y == t.b.y;
  if (pointS || pointT)
  {
    const Segment2& line = pointS ? t : s;
    const Point2 p = pointS ? s.a : t.a;
    return (pointS && pointT) ? (p.x == line.a.x && p.y == line.a.y)
                              : ToCgal(line).has_on(Kernel::Point_2(p.x, p.y));
  }
  return CGAL::do_intersect(ToCgal(s), ToCgal(t));
}

bool SegmentsCross(const Segment2& s, const Segment2& t)
{
  const Kernel::Point_2 a(s.a.x, s.a.y);
  const Kernel::Point_2 b(s.b.x, s.b.y);
  const Kernel::Point_2 c(t.a.x, t.a.y);
  const Kernel::Point_2 d(t.b.x, t.b.y);
  const CGAL::Orientation sideOfC = CGAL::orientation(a, b, c);
  const CGAL::Orientation sideOfD = CGAL::orientation(a, b, d);
  if (sideOfC == CGAL::COLLINEAR || sideOfD == CGAL::COLLINEAR || sideOfC == sideOfD)
  {
    return false;
  }
  const CGAL::Orientation sideOfA = CGAL::orientation(c, d, a);
  const CGAL::Orientation sideOfB = CGAL::orientation(c, d, b);
  return sideOfA != CGAL::COLLINEAR && sideOfB != CGAL::COLLINEAR && sideOfA != sideOfB;
}

std::vector<std::pair<std::size_t, std::size_t>> BoxPairs(const std::vector<Segment2>& segments)
{
  using IndexBox = CGAL::Box_intersection_d::Box_with_info_d<double, 2, std::size_t>;
  std::vector<IndexBox> boxes;
  boxes.reserve(segments.size());
  for (std::size_t i = 0; i < segments.size(); ++i)
  {
    const Segment2& s = segments[i];
    const Segment2 bounds = BoxOf(s);
    const CGAL::Bbox_2 box(bounds.a.x, bounds.a.y, bounds.b.x, bounds.b.y);
    boxes.emplace_back(box, i);
  }
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), [&pairs](const IndexBox& a, const IndexBox& b) {
    pairs.emplace_back(std::min(a.info(), b.info()), std::max(a.info(), b.info()));
  });
  // The sweep's order depends on its random splits: sorted, the callers' output does not.
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

} // namespace ags
