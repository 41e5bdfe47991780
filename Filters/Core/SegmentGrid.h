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
#include <tuple>
#include <utility>
#include <vector>

namespace ags
{

struct Segment2
{
  Point2 a;
  Point2 b;
};

/// The bounding box of s, from its low corner a to its high corner b.
inline Segment2 BoxOf(const Segment2& s)
{
  return { { std::min(s.a.x, s.b.x), std::min(s.a.y, s.b.y) }, { std::max(s.a.x, s.b.x), std::max(s.a.y, s.b.y) } };
}

/// Whether two boxes, each from its low corner a to its high corner b, meet.
inline bool BoxesMeet(const Segment2& box, Point2 low, Point2 high)
{
  return box.b.x >= low.x && box.a.x <= high.x && box.b.y >= low.y && box.a.y <= high.y;
}

/// Whether two closed segments (either may be a point) meet, by CGAL's exact predicates:
/// collinear segments meet only where they overlap or touch.
bool SegmentsMeet(const Segment2& s, const Segment2& t);

/// Whether two segments cross at a point inside both (no end of either lies on the other,
/// and they are not collinear), by CGAL's exact predicates.
bool SegmentsCross(const Segment2& s, const Segment2& t);

/// Every pair (i, j), i < j, of segments whose closed bounding boxes meet, in increasing
/// order, by CGAL's box_intersection_d (a sweep): O(n log² n + pairs). For the all-pairs
/// queries over a diagram's lines, where a grid's cells grow with the lines (no smaller
/// than the mean line) and a staircase's lines, half the face long, share a few cells:
/// the grid tested about n² / 16 entries, most of them far apart.
std::vector<std::pair<std::size_t, std::size_t>> BoxPairs(const std::vector<Segment2>& segments);

class SegmentGrid
{
public:
  /// The marks that let Touches test each segment once per query, for one grid. Threads
  /// that query a grid at the same time pass a Scratch each.
  class Scratch
  {
  public:
    explicit Scratch(const SegmentGrid& grid)
      : Stamp(grid.size(), 0)
    {
    }

  private:
    friend class SegmentGrid;
    /// Starts a query: each segment is visited once per query.
    void NextQuery()
    {
      if (++this->Query == 0)
      {
        std::fill(this->Stamp.begin(), this->Stamp.end(), 0);
        this->Query = 1;
      }
    }
    bool FirstVisit(std::size_t i)
    {
      if (this->Stamp[i] == this->Query)
      {
        return false;
      }
      this->Stamp[i] = this->Query;
      return true;
    }
    std::vector<std::uint32_t> Stamp;
    std::uint32_t Query = 0;
  };

  /// Segments may be degenerate (a == b): a grid of points.
  explicit SegmentGrid(std::vector<Segment2> segments);

  const Segment2& operator[](std::size_t i) const { return this->Segments[i]; }
  std::size_t size() const { return this->Segments.size(); }

  /// Calls visit(i) once for each segment whose bounding box meets the box [low, high], in
  /// the order of the cells (row by row) and of the segments in them; `visit` may query the
  /// grid again. Safe to call from several threads at once. (A template: the call is
  /// inlined, the hot loop of stage 2.)
  template <typename Visit>
  void VisitBox(Point2 low, Point2 high, Visit&& visit) const
  {
    // A segment spanning several cells is reported only from the first cell of the
    // overlap of its cells with the query's: its own first column or row, or else the
    // query's. That needs no marks per query, so queries keep no state (they may nest or
    // run in parallel), and it is the cell where a marking walk would meet it first.
    const std::size_t x0 = this->Column(low.x);
    const std::size_t x1 = this->Column(high.x);
    const std::size_t y0 = this->Row(low.y);
    const std::size_t y1 = this->Row(high.y);
    for (std::size_t y = y0; y <= y1; ++y)
    {
      for (std::size_t x = x0; x <= x1; ++x)
      {
        const std::size_t c = this->CellIndex(x, y);
        for (std::size_t e = this->CellStart[c]; e < this->CellStart[c + 1]; ++e)
        {
          const Entry& entry = this->Entries[e];
          if (!(entry.firstColumn || x == x0) || !(entry.firstRow || y == y0))
          {
            continue;
          }
          const Segment2& box = this->Boxes[entry.segment];
          if (BoxesMeet(box, low, high))
          {
            visit(static_cast<std::size_t>(entry.segment));
          }
        }
      }
    }
  }

  /// The place of segment i in the order in which VisitBox(low, high, ...) reports the
  /// segments whose boxes meet its box [low, high]: it reports them in the order of these
  /// (row, column, segment), the first cell of the overlap of its cells with the query's.
  std::tuple<std::size_t, std::size_t, std::size_t> VisitRank(std::size_t i, Point2 low) const
  {
    const Segment2& box = this->Boxes[i];
    return { this->Row(std::max(box.a.y, low.y)), this->Column(std::max(box.a.x, low.x)), i };
  }

  /// Whether the closed segment [a, b] touches a segment for which `ignore(i)` is false,
  /// decided by CGAL's exact predicates. Walks only the cells the segment crosses. (A
  /// template: `ignore` is inlined, it runs for every segment near a visibility test.)
  /// `scratch` belongs to the calling thread.
  template <typename Ignore>
  bool Touches(Point2 a, Point2 b, Scratch& scratch, Ignore&& ignore) const;
  /// The same with the grid's own scratch: one thread at a time.
  template <typename Ignore>
  bool Touches(Point2 a, Point2 b, Ignore&& ignore) const
  {
    return this->Touches(a, b, this->OwnScratch, ignore);
  }

private:
  /// A segment listed in a cell, with whether the cell is in the segment's first column
  /// and row (segments are counted in 32 bits: a face of 2^32 would not fit in memory).
  struct Entry
  {
    std::uint32_t segment;
    bool firstColumn;
    bool firstRow;
  };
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
  std::vector<Segment2> Segments;
  std::vector<Segment2> Boxes; ///< each segment's bounding box, from corner a to corner b
  Point2 Low;
  double CellSize = 1.0;
  std::size_t NX = 1;
  std::size_t NY = 1;
  std::vector<std::size_t> CellStart; ///< CSR layout: cell c holds Entries[CellStart[c] ..]
  std::vector<Entry> Entries;
  mutable Scratch OwnScratch;
};

/// The walk along the cells a segment crosses, with the cells beside them.
template <typename Ignore>
bool SegmentGrid::Touches(Point2 a, Point2 b, Scratch& scratch, Ignore&& ignore) const
{
  scratch.NextQuery();
  const Segment2 query{ a, b };
  // Segments whose boxes miss the query's cannot meet it: most of those in the cells beside
  // the walk, each of which would otherwise cost an exact test.
  const Segment2 box = BoxOf(query);
  auto cellTouches = [&](std::size_t x, std::size_t y) {
    const std::size_t c = this->CellIndex(x, y);
    for (std::size_t e = this->CellStart[c]; e < this->CellStart[c + 1]; ++e)
    {
      const std::size_t i = this->Entries[e].segment;
      if (scratch.FirstVisit(i) && BoxesMeet(this->Boxes[i], box.a, box.b) && !ignore(i) &&
        SegmentsMeet(query, this->Segments[i]))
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

#endif
