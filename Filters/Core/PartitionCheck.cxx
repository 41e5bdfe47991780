// SPDX-License-Identifier: GPL-3.0-or-later
#include "PartitionCheck.h"

#include "ExactWedge.h"
#include "SegmentGrid.h"
#include "Threads.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/box_intersection_d.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <sstream>
#include <utility>

namespace ags
{
namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_2;
using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 2, std::size_t>;

/// Twice a polygon's signed area, from its first point (coordinates far from the 2D
/// frame's origin would otherwise cancel catastrophically), with the sign decided exactly.
struct TwiceArea
{
  double value = 0.0;
  CGAL::Sign sign = CGAL::ZERO;

  TwiceArea(const std::vector<Point2>& points, const std::vector<std::size_t>& ids)
  {
    if (ids.size() < 3)
    {
      return;
    }
    const Point2 reference = points[ids.front()];
    double magnitudes = 0.0; // the sum of the products' magnitudes, for the error bound
    for (std::size_t k = 1; k + 1 < ids.size(); ++k)
    {
      const Point2 u = points[ids[k]] - reference;
      const Point2 v = points[ids[k + 1]] - reference;
      this->value += u.x * v.y - u.y * v.x;
      magnitudes += std::fabs(u.x * v.y) + std::fabs(u.y * v.x);
    }
    // Each term is off by a few units in the last place of its products, the sum by one
    // per term: the sign is certain beyond that bound (and above the range where products
    // lose bits to underflow). Below it, slivers and nearly collinear corners, rational
    // arithmetic on the coordinates decides.
    const double bound = static_cast<double>(ids.size() + 8) * std::numeric_limits<double>::epsilon() * magnitudes;
    if (std::fabs(this->value) > bound && magnitudes > 1e-280)
    {
      this->sign = this->value > 0.0 ? CGAL::POSITIVE : CGAL::NEGATIVE;
      return;
    }
    CGAL::Exact_rational exact = 0;
    for (std::size_t k = 0; k < ids.size(); ++k)
    {
      const Point2& p = points[ids[k]];
      const Point2& q = points[ids[(k + 1) % ids.size()]];
      exact += CGAL::Exact_rational(p.x) * CGAL::Exact_rational(q.y) -
        CGAL::Exact_rational(p.y) * CGAL::Exact_rational(q.x);
    }
    this->sign = CGAL::sign(exact);
  }
};

constexpr std::size_t LargePart = 64;

/// A part as CGAL points (a range of one array for all parts) with its bounding box, and
/// for a large part a grid of its edges: a long part beside many small ones would otherwise
/// make the pairwise test quadratic.
struct Part
{
  const Point* points;
  std::size_t count;
  CGAL::Bbox_2 box;
  std::unique_ptr<SegmentGrid> edges; ///< edge k from vertex k to k + 1; parts over LargePart
  std::size_t size() const { return this->count; }
  /// Builds the grid of a large part's edges, once: only for parts whose box meets another
  /// part's (a face left whole, one part of every bridge walked both ways, needs none).
  void GridEdges()
  {
    if (this->count <= LargePart || this->edges)
    {
      return;
    }
    std::vector<Segment2> segments;
    segments.reserve(this->count);
    for (std::size_t k = 0; k < this->count; ++k)
    {
      const Point& a = this->At(k);
      const Point& b = this->At(k + 1);
      segments.push_back({ { a.x(), a.y() }, { b.x(), b.y() } });
    }
    this->edges = std::make_unique<SegmentGrid>(std::move(segments));
  }
  /// Vertex k, for k < 2 * count (indices go round at most once: no division).
  const Point& At(std::size_t k) const { return this->points[k < this->count ? k : k - this->count]; }
  const Point& Before(std::size_t k) const { return this->At(k + this->count - 1); }
  /// Calls visit(k) for each edge k whose bounding box meets `box` (and maybe a few more).
  template <typename Visit>
  void VisitEdgesNear(const CGAL::Bbox_2& box, Visit&& visit) const
  {
    if (this->edges)
    {
      this->edges->VisitBox({ box.xmin(), box.ymin() }, { box.xmax(), box.ymax() }, visit);
      return;
    }
    for (std::size_t k = 0; k < this->count; ++k)
    {
      if (CGAL::do_overlap(this->At(k).bbox() + this->At(k + 1).bbox(), box))
      {
        visit(k);
      }
    }
  }
};

/// Whether the interiors of two parts share a point. Where the boundaries meet, the parts
/// overlap exactly when their interior wedges overlap at a vertex of either, or when two
/// edges cross; where they do not meet, when one lies inside the other.
bool Overlap(const Part& p, const Part& q)
{
  bool contact = false;
  bool overlap = false;
  // The interior wedge of part `a` at its vertex k is from the next vertex round to the
  // previous one; at a point inside its edge k, the half-plane left of it. A vertex of a
  // inside b's box starts an edge of a that meets that box.
  auto vertexOnOther = [&](const Part& a, const Part& b) {
    a.VisitEdgesNear(b.box, [&](std::size_t k) {
      const Point& v = a.At(k);
      if (overlap || !CGAL::do_overlap(v.bbox(), b.box))
      {
        return;
      }
      b.VisitEdgesNear(v.bbox(), [&](std::size_t j) {
        const Point& s = b.At(j);
        const Point& t = b.At(j + 1);
        if (overlap)
        {
          return;
        }
        if (v == s)
        {
          contact = true;
          overlap = exact::WedgesOverlap(v, a.At(k + 1), a.Before(k), t, b.Before(j));
        }
        else if (v != t && CGAL::do_overlap(v.bbox(), s.bbox() + t.bbox()) &&
          CGAL::orientation(s, v, t) == CGAL::COLLINEAR && CGAL::collinear_are_ordered_along_line(s, v, t))
        {
          contact = true;
          overlap = exact::WedgesOverlap(v, a.At(k + 1), a.Before(k), t, s);
        }
      });
    });
    return overlap;
  };
  if (vertexOnOther(p, q) || vertexOnOther(q, p))
  {
    return true;
  }
  p.VisitEdgesNear(q.box, [&](std::size_t i) {
    const Point& a = p.At(i);
    const Point& b = p.At(i + 1);
    const CGAL::Bbox_2 edgeBox = a.bbox() + b.bbox();
    q.VisitEdgesNear(edgeBox, [&](std::size_t j) {
      const Point& c = q.At(j);
      const Point& d = q.At(j + 1);
      if (overlap || !CGAL::do_overlap(edgeBox, c.bbox() + d.bbox()))
      {
        return; // edges that cross share a point of both boxes
      }
      const auto o1 = CGAL::orientation(a, b, c);
      const auto o2 = CGAL::orientation(a, b, d);
      const auto o3 = CGAL::orientation(c, d, a);
      const auto o4 = CGAL::orientation(c, d, b);
      overlap = o1 != CGAL::COLLINEAR && o2 != CGAL::COLLINEAR && o1 != o2 &&
        o3 != CGAL::COLLINEAR && o4 != CGAL::COLLINEAR && o3 != o4;
    });
  });
  if (overlap)
  {
    return true;
  }
  if (contact)
  {
    return false;
  }
  return CGAL::bounded_side_2(q.points, q.points + q.count, p.points[0], Kernel()) ==
    CGAL::ON_BOUNDED_SIDE ||
    CGAL::bounded_side_2(p.points, p.points + p.count, q.points[0], Kernel()) ==
    CGAL::ON_BOUNDED_SIDE;
}

/// Whether a polygon of a few corners is simple, by CGAL's predicates on each pair of edges:
/// for the many small parts of a partition this costs a tenth of CGAL::is_simple_2's sweep,
/// which allocates its event structures for every polygon.
constexpr std::size_t SmallPart = 8;
bool IsSimpleSmall(const std::vector<Point>& corners)
{
  const std::size_t n = corners.size();
  auto at = [&](std::size_t k) -> const Point& { return corners[k % n]; };
  for (std::size_t i = 0; i < n; ++i)
  {
    // Edge i and the next one overlap beyond their shared corner where they fold back.
    const Point& a = at(i);
    const Point& b = at(i + 1);
    const Point& c = at(i + 2);
    if (a == b ||
      (CGAL::orientation(a, b, c) == CGAL::COLLINEAR && !CGAL::collinear_are_ordered_along_line(a, b, c)))
    {
      return false;
    }
    // Edges that do not share a corner must not meet.
    const CGAL::Bbox_2 box = a.bbox() + b.bbox();
    for (std::size_t j = i + 2; j < n && !(i == 0 && j == n - 1); ++j)
    {
      const Point& d = at(j);
      const Point& e = at(j + 1);
      if (CGAL::do_overlap(box, d.bbox() + e.bbox()) &&
        CGAL::do_intersect(Kernel::Segment_2(a, b), Kernel::Segment_2(d, e)))
      {
        return false;
      }
    }
  }
  return true;
}

bool IsSimple(const std::vector<Point>& corners)
{
  return corners.size() <= SmallPart ? IsSimpleSmall(corners)
                                     : CGAL::is_simple_2(corners.begin(), corners.end(), Kernel());
}

/// Parts between progress reports (and abort checks): about a millisecond of checks.
constexpr std::size_t PartsPerReport = 1024;

std::string Name(std::size_t part)
{
  return "virtual face " + std::to_string(part);
}

/// Parts per thread at least for the checks of each part on its own.
constexpr std::size_t PartsPerThread = 1 << 13;

/// What the checks of a part on its own find, in the order CheckPartsAndEdges reports them.
enum class PartShape : unsigned char
{
  NotCounterClockwise,
  WalksAnEdgeBothWays, ///< simple but for that edge at best: not tested further
  NotSimple,
  Simple,
};

struct ShapeOfPart
{
  double twiceArea;
  PartShape shape;
};

/// Each part's area and shape, on `threads` threads (each part on its own: two thirds of the
/// check's work at 10^6 vertices), from `from` to `to` of `progress`.
std::vector<ShapeOfPart> ShapesOfParts(const std::vector<Point2>& points,
  const std::vector<std::vector<std::size_t>>& polygons, unsigned threads, const ProgressCallback& progress,
  double from, double to)
{
  std::vector<ShapeOfPart> shapes(polygons.size());
  ChunkProgress partProgress(progress, from, to, PartsPerReport);
  ForEachChunk(polygons.size(), ThreadCount(threads, polygons.size(), PartsPerThread),
    [&](std::size_t chunk, std::size_t first, std::size_t last) {
      std::vector<Point> corners; // reused for every part of the chunk
      for (std::size_t p = first; p < last; ++p)
      {
        partProgress.Step(chunk, p - first, last - first);
        const auto& ids = polygons[p];
        const TwiceArea area(points, ids);
        PartShape shape = PartShape::NotCounterClockwise;
        if (area.sign == CGAL::POSITIVE)
        {
          corners.clear();
          for (std::size_t id : ids)
          {
            corners.emplace_back(points[id].x, points[id].y);
          }
          shape = WalksAnEdgeBothWays(ids) ? PartShape::WalksAnEdgeBothWays
            : IsSimple(corners)            ? PartShape::Simple
                                           : PartShape::NotSimple;
        }
        shapes[p] = { area.value, shape };
      }
    });
  return shapes;
}

/// Every check but the overlap test; tells whether a part walks an edge both ways (repeats
/// a point). A function of its own, so that its memory is freed, and reused, before the
/// overlap test allocates. Points and edges are counted in `Index`: 32 bits where they fit,
/// which halves the edge table of a 10^6-vertex face (2.5·10^6 edges, stage 3's peak). The
/// parts' own checks run first, on the threads; the edges are then matched part by part,
/// and the first problem is reported as one pass over the parts would meet it.
template <typename Index>
std::string CheckPartsAndEdges(const std::vector<Point2>& points,
  const std::vector<std::vector<std::size_t>>& loops,
  const std::vector<std::vector<std::size_t>>& polygons, bool& anyWalksBothWays,
  const ProgressCallback& progress, unsigned threads)
{
  const std::vector<ShapeOfPart> shapes = ShapesOfParts(points, polygons, threads, progress, 0.0, 0.5);
  // Each directed edge once; boundary sub-edges in the face's direction, others both ways.
  // The edges are kept by their start point (counted, then filled), a few per point, so that
  // finding one is a short scan and nothing is allocated per edge.
  struct DirectedEdge
  {
    Index to;
    Index owner;
    bool boundary;
  };
  std::vector<Index> first(points.size() + 1, 0);
  for (const auto& ids : polygons)
  {
    for (std::size_t id : ids)
    {
      ++first[id + 1];
    }
  }
  for (std::size_t v = 0; v < points.size(); ++v)
  {
    first[v + 1] += first[v];
  }
  std::vector<DirectedEdge> edges(first.back());
  std::vector<Index> filled(first.begin(), first.end() - 1);
  auto find = [&](std::size_t from, std::size_t to) -> DirectedEdge* {
    for (Index e = first[from]; e < filled[from]; ++e)
    {
      if (edges[e].to == to)
      {
        return &edges[e];
      }
    }
    return nullptr;
  };

  double partsArea = 0.0;
  const LoopProgress edgeProgress(progress, polygons.size(), 0.5, 0.8, PartsPerReport);
  for (std::size_t p = 0; p < polygons.size(); ++p)
  {
    edgeProgress(p);
    const auto& ids = polygons[p];
    if (shapes[p].shape == PartShape::NotCounterClockwise)
    {
      return Name(p) + " is not a counter-clockwise polygon of positive area";
    }
    partsArea += shapes[p].twiceArea;
    for (std::size_t k = 0; k < ids.size(); ++k)
    {
      const std::size_t from = ids[k];
      const std::size_t to = ids[(k + 1) % ids.size()];
      if (const DirectedEdge* known = find(from, to))
      {
        return Name(p) + " walks its edge from point " + std::to_string(from) + " to point " +
          std::to_string(to) + " the same way as " + Name(known->owner);
      }
      edges[filled[from]++] = { static_cast<Index>(to), static_cast<Index>(p), false };
    }
    // A part that walks a bridge both ways repeats the bridge's ends; the overlap test
    // still finds any crossing of its edges with another part's.
    anyWalksBothWays = anyWalksBothWays || shapes[p].shape == PartShape::WalksAnEdgeBothWays;
    if (shapes[p].shape == PartShape::NotSimple)
    {
      return Name(p) + " is not a simple polygon";
    }
  }
  double faceArea = 0.0;
  for (const auto& loop : loops)
  {
    faceArea += TwiceArea(points, loop).value;
    for (std::size_t k = 0; k < loop.size(); ++k)
    {
      DirectedEdge* owned = find(loop[k], loop[(k + 1) % loop.size()]);
      if (!owned)
      {
        return "the boundary from point " + std::to_string(loop[k]) + " to point " +
          std::to_string(loop[(k + 1) % loop.size()]) + " belongs to no virtual face";
      }
      owned->boundary = true;
    }
  }
  // The first unmatched edge in the order of (from, to). An edge walked against a boundary
  // sub-edge is unmatched too: the part lies outside the face there.
  for (std::size_t from = 0; from < points.size(); ++from)
  {
    const DirectedEdge* unmatched = nullptr;
    for (Index e = first[from]; e < filled[from]; ++e)
    {
      const DirectedEdge* reverse = edges[e].boundary ? nullptr : find(edges[e].to, from);
      if (!edges[e].boundary && (!reverse || reverse->boundary) &&
        (!unmatched || edges[e].to < unmatched->to))
      {
        unmatched = &edges[e];
      }
    }
    if (unmatched)
    {
      const DirectedEdge* reverse = find(unmatched->to, from);
      return Name(unmatched->owner) + " has the edge from point " + std::to_string(from) +
        " to point " + std::to_string(unmatched->to) +
        (reverse ? ", which runs against the boundary there"
                 : ", which is neither boundary nor shared with another virtual face");
    }
  }
  // In exact arithmetic the edges matched above make the areas sum to the face's (every
  // inner edge cancels its reverse): the sum only guards the checks above, on the face's own
  // scale.
  if (std::fabs(partsArea - faceArea) > 1e-9 * std::fabs(faceArea))
  {
    std::ostringstream s;
    s << "the virtual faces' areas sum to " << 0.5 * partsArea << ", not to the face's area "
      << 0.5 * faceArea;
    return s.str();
  }
  return std::string();
}

} // namespace

std::pair<std::size_t, std::size_t> FirstOverlap(const std::vector<Point2>& points,
  const std::vector<std::vector<std::size_t>>& polygons)
{
  std::size_t cornerCount = 0;
  for (const auto& ids : polygons)
  {
    cornerCount += ids.size();
  }
  std::vector<Point> corners; // all parts' corners, filled before any part points into it
  corners.reserve(cornerCount);
  for (const auto& ids : polygons)
  {
    for (std::size_t id : ids)
    {
      corners.emplace_back(points[id].x, points[id].y);
    }
  }
  std::vector<Part> parts;
  parts.reserve(polygons.size());
  std::vector<Box> boxes;
  boxes.reserve(polygons.size());
  const Point* begin = corners.data();
  for (std::size_t p = 0; p < polygons.size(); ++p)
  {
    const std::size_t count = polygons[p].size();
    parts.push_back({ begin, count, CGAL::bbox_2(begin, begin + count), nullptr });
    boxes.emplace_back(parts.back().box, p);
    begin += count;
  }
  std::pair<std::size_t, std::size_t> first{ NoPart, NoPart };
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), [&](const Box& a, const Box& b) {
    const std::pair<std::size_t, std::size_t> pair = std::minmax(a.info(), b.info());
    if (pair >= first)
    {
      return;
    }
    parts[pair.first].GridEdges();
    parts[pair.second].GridEdges();
    if (Overlap(parts[pair.first], parts[pair.second]))
    {
      first = pair;
    }
  });
  return first;
}

bool WalksAnEdgeBothWays(const std::vector<std::size_t>& polygon)
{
  if (polygon.size() <= SmallPart)
  {
    // No allocation for the many small parts.
    for (std::size_t i = 0; i < polygon.size(); ++i)
    {
      if (std::find(polygon.begin() + i + 1, polygon.end(), polygon[i]) != polygon.end())
      {
        return true;
      }
    }
    return false;
  }
  // Where the ids lie close together, a mark per id instead of a sorted copy: a face left
  // whole by its bridges is one part of all its points (2·10^5 on a plate of 4,000 round
  // holes), sorted twice per stage 3.
  const auto range = std::minmax_element(polygon.begin(), polygon.end());
  const std::size_t low = *range.first;
  const std::size_t span = *range.second - low + 1;
  if (span / 64 < polygon.size())
  {
    std::vector<bool> seen(span, false);
    for (std::size_t id : polygon)
    {
      if (seen[id - low])
      {
        return true;
      }
      seen[id - low] = true;
    }
    return false;
  }
  std::vector<std::size_t> sorted(polygon);
  std::sort(sorted.begin(), sorted.end());
  return std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end();
}

std::string CheckPartition(const std::vector<Point2>& points,
  const std::vector<std::vector<std::size_t>>& loops,
  const std::vector<std::vector<std::size_t>>& polygons, OverlapTest overlapTest,
  const ProgressCallback& progress, unsigned threads)
{
  bool anyWalksBothWays = false;
  std::size_t edgeCount = 0;
  for (const auto& ids : polygons)
  {
    edgeCount += ids.size();
  }
  std::string problem =
    std::max({ points.size(), edgeCount, polygons.size() }) < std::numeric_limits<std::uint32_t>::max()
    ? CheckPartsAndEdges<std::uint32_t>(points, loops, polygons, anyWalksBothWays, progress, threads)
    : CheckPartsAndEdges<std::size_t>(points, loops, polygons, anyWalksBothWays, progress, threads);
  ReportProgress(progress, 0.8);
  if (!problem.empty() || (overlapTest == OverlapTest::WhereUnproven && !anyWalksBothWays))
  {
    return problem;
  }
  const auto overlap = FirstOverlap(points, polygons);
  return overlap.first == NoPart ? std::string() : Name(overlap.first) + " and " + Name(overlap.second) + " overlap";
}

} // namespace ags
