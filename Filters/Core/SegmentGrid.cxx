// SPDX-License-Identifier: GPL-3.0-or-later
#include "SegmentGrid.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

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

bool Intersect(const Segment2& s, const Segment2& t)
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
} // namespace

SegmentGrid::SegmentGrid(std::vector<Segment2> segments)
  : Segments(std::move(segments))
{
  const std::size_t n = std::max<std::size_t>(this->Segments.size(), 1);
  Point2 high{ -HUGE_VAL, -HUGE_VAL };
  this->Low = { HUGE_VAL, HUGE_VAL };
  double lengthSum = 0.0;
  for (const Segment2& s : this->Segments)
  {
    this->Low = { std::min({ this->Low.x, s.a.x, s.b.x }), std::min({ this->Low.y, s.a.y, s.b.y }) };
    high = { std::max({ high.x, s.a.x, s.b.x }), std::max({ high.y, s.a.y, s.b.y }) };
    lengthSum += Length(s.b - s.a);
  }
  if (this->Segments.empty())
  {
    this->Low = high = { 0.0, 0.0 };
  }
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

  // Two passes (count, fill) into one flat array: no per-cell vectors.
  std::vector<std::size_t> counts(this->NX * this->NY + 1, 0);
  auto forCells = [this](const Segment2& s, auto&& visit) {
    const std::size_t x0 = this->Column(std::min(s.a.x, s.b.x));
    const std::size_t x1 = this->Column(std::max(s.a.x, s.b.x));
    const std::size_t y0 = this->Row(std::min(s.a.y, s.b.y));
    const std::size_t y1 = this->Row(std::max(s.a.y, s.b.y));
    for (std::size_t y = y0; y <= y1; ++y)
    {
      for (std::size_t x = x0; x <= x1; ++x)
      {
        visit(this->CellIndex(x, y));
      }
    }
  };
  for (const Segment2& s : this->Segments)
  {
    forCells(s, [&](std::size_t c) { ++counts[c + 1]; });
  }
  for (std::size_t c = 1; c < counts.size(); ++c)
  {
    counts[c] += counts[c - 1];
  }
  this->CellStart = counts;
  this->Entries.resize(counts.back());
  for (std::size_t i = 0; i < this->Segments.size(); ++i)
  {
    forCells(this->Segments[i], [&](std::size_t c) { this->Entries[counts[c]++] = i; });
  }
  this->Stamp.assign(this->Segments.size(), 0);
}

bool SegmentGrid::FirstVisit(std::size_t i) const
{
  if (this->Stamp[i] == this->Query)
  {
    return false;
  }
  this->Stamp[i] = this->Query;
  return true;
}

const std::vector<std::size_t>& SegmentGrid::CollectBox(Point2 low, Point2 high) const
{
  if (++this->Query == 0)
  {
    std::fill(this->Stamp.begin(), this->Stamp.end(), 0);
    this->Query = 1;
  }
  // `visit` may query this grid again, so each nesting depth has a buffer of its own (kept
  // between queries to save allocations).
  if (this->Depth == this->Found.size())
  {
    this->Found.emplace_back();
  }
  std::vector<std::size_t>& found = this->Found[this->Depth];
  found.clear();
  const std::size_t x0 = this->Column(low.x);
  const std::size_t x1 = this->Column(high.x);
  const std::size_t y1 = this->Row(high.y);
  for (std::size_t y = this->Row(low.y); y <= y1; ++y)
  {
    for (std::size_t x = x0; x <= x1; ++x)
    {
      const std::size_t c = this->CellIndex(x, y);
      for (std::size_t e = this->CellStart[c]; e < this->CellStart[c + 1]; ++e)
      {
        const std::size_t i = this->Entries[e];
        const Segment2& s = this->Segments[i];
        if (std::max(s.a.x, s.b.x) >= low.x && std::min(s.a.x, s.b.x) <= high.x &&
          std::max(s.a.y, s.b.y) >= low.y && std::min(s.a.y, s.b.y) <= high.y &&
          this->FirstVisit(i))
        {
          found.push_back(i);
        }
      }
    }
  }
  return found;
}

bool SegmentGrid::Touches(
  Point2 a, Point2 b, const std::function<bool(std::size_t)>& ignore) const
{
  if (++this->Query == 0)
  {
    std::fill(this->Stamp.begin(), this->Stamp.end(), 0);
    this->Query = 1;
  }
  const Segment2 query{ a, b };
  auto cellTouches = [&](std::size_t x, std::size_t y) {
    const std::size_t c = this->CellIndex(x, y);
    for (std::size_t e = this->CellStart[c]; e < this->CellStart[c + 1]; ++e)
    {
      const std::size_t i = this->Entries[e];
      if (this->FirstVisit(i) && !ignore(i) && Intersect(query, this->Segments[i]))
      {
        return true;
      }
    }
    return false;
  };
  // Walk the cells along the segment (Amanatides and Woo), widened by one cell on each
  // side so that rounding at cell borders cannot skip a segment.
  std::size_t x = this->Column(a.x);
  std::size_t y = this->Row(a.y);
  const std::size_t xEnd = this->Column(b.x);
  const std::size_t yEnd = this->Row(b.y);
  const Point2 d = b - a;
  const int stepX = d.x > 0 ? 1 : (d.x < 0 ? -1 : 0);
  const int stepY = d.y > 0 ? 1 : (d.y < 0 ? -1 : 0);
  auto boundary = [this](std::size_t cell, int step, double low) {
    return low + this->CellSize * static_cast<double>(cell + (step > 0 ? 1 : 0));
  };
  double tMaxX = stepX ? (boundary(x, stepX, this->Low.x) - a.x) / d.x : HUGE_VAL;
  double tMaxY = stepY ? (boundary(y, stepY, this->Low.y) - a.y) / d.y : HUGE_VAL;
  const double tDeltaX = stepX ? this->CellSize / std::fabs(d.x) : HUGE_VAL;
  const double tDeltaY = stepY ? this->CellSize / std::fabs(d.y) : HUGE_VAL;
  const std::size_t limit = this->NX + this->NY + 2;
  for (std::size_t steps = 0; steps <= limit; ++steps)
  {
    for (std::size_t yy = y > 0 ? y - 1 : 0; yy <= std::min(y + 1, this->NY - 1); ++yy)
    {
      for (std::size_t xx = x > 0 ? x - 1 : 0; xx <= std::min(x + 1, this->NX - 1); ++xx)
      {
        if (cellTouches(xx, yy))
        {
          return true;
        }
      }
    }
    if (x == xEnd && y == yEnd)
    {
      break;
    }
    // Rounding may reach one end coordinate early: then only the other one moves.
    if ((tMaxX < tMaxY && x != xEnd) || y == yEnd)
    {
      x = static_cast<std::size_t>(static_cast<long long>(x) + stepX);
      tMaxX += tDeltaX;
    }
    else
    {
      y = static_cast<std::size_t>(static_cast<long long>(y) + stepY);
      tMaxY += tDeltaY;
    }
  }
  return false;
}

} // namespace ags
