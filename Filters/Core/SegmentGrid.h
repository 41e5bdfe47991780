// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file SegmentGrid.h
 * @brief A uniform grid over a face's boundary segments in its 2D frame, for the nearest-
 * edge and visibility queries of stages 2 and 3 (the Cartesian grid of paper 5.5): cost per
 * query grows with the segments near the query, not with the face.
 */
#ifndef ags_SegmentGrid_h
#define ags_SegmentGrid_h

#include "Geometry.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <vector>

namespace ags
{

struct Segment2
{
  Point2 a;
  Point2 b;
};

class SegmentGrid
{
public:
  /// Segments may be degenerate (a == b): a grid of points.
  explicit SegmentGrid(std::vector<Segment2> segments);

  const Segment2& operator[](std::size_t i) const { return this->Segments[i]; }
  std::size_t size() const { return this->Segments.size(); }

  /// Calls visit(i) once for each segment whose bounding box meets the box [low, high];
  /// `visit` may query the grid again. (A template: the call is inlined, the hot loop of
  /// stage 2.)
  template <typename Visit>
  void VisitBox(Point2 low, Point2 high, Visit&& visit) const
  {
    const std::vector<std::size_t>& found = this->CollectBox(low, high);
    ++this->Depth;
    for (std::size_t i : found)
    {
      visit(i);
    }
    --this->Depth;
  }

  /// Whether the closed segment [a, b] touches a segment for which `ignore(i)` is false,
  /// decided by CGAL's exact predicates. Walks only the cells the segment crosses.
  bool Touches(Point2 a, Point2 b, const std::function<bool(std::size_t)>& ignore) const;

private:
  /// The segments VisitBox visits, collected first into this nesting depth's buffer.
  const std::vector<std::size_t>& CollectBox(Point2 low, Point2 high) const;
  std::size_t CellIndex(std::size_t ix, std::size_t iy) const { return iy * this->NX + ix; }
  std::size_t Column(double x) const
  {
    const double cell = std::floor((x - this->Low.x) / this->CellSize);
    return static_cast<std::size_t>(std::clamp(cell, 0.0, static_cast<double>(this->NX - 1)));
  }
  std::size_t Row(double y) const
  {
    const double cell = std::floor((y - this->Low.y) / this->CellSize);
    return static_cast<std::size_t>(std::clamp(cell, 0.0, static_cast<double>(this->NY - 1)));
  }
  /// Each segment visited once per query.
  bool FirstVisit(std::size_t i) const;

  std::vector<Segment2> Segments;
  Point2 Low;
  double CellSize = 1.0;
  std::size_t NX = 1;
  std::size_t NY = 1;
  std::vector<std::size_t> CellStart; ///< CSR layout: cell c holds Entries[CellStart[c] ..]
  std::vector<std::size_t> Entries;
  mutable std::vector<std::uint32_t> Stamp;
  mutable std::uint32_t Query = 0;
  /// VisitBox's buffers, per nesting depth (a deque: a deeper query adding one leaves the
  /// shallower ones in place).
  mutable std::deque<std::vector<std::size_t>> Found;
  mutable std::size_t Depth = 0;
};

} // namespace ags

#endif
