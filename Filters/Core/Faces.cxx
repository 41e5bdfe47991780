// SPDX-License-Identifier: GPL-3.0-or-later
#include "Faces.h"

#include "FrameReading.h"
#include "InputError.h"
#include "LoopNesting.h"
#include "Threads.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/convex_hull_2.h>
#include <CGAL/intersections.h>
#include <CGAL/min_quadrilateral_2.h>

#include <boost/iterator/transform_iterator.hpp>

#include <algorithm>
#include <array>
#include <functional>
#include <cmath>
#include <iterator>
#include <map>
#include <numeric>
#include <optional>
#include <sstream>
#include <string>

namespace ags
{
namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using CgalPoint = Kernel::Point_2;
using IndexBox = CGAL::Box_intersection_d::Box_with_info_d<double, 2, std::size_t>;

// Relative tolerances, as fractions of a loop's bounding-box diagonal (with those of
// FrameReading.h, which the later stages share).
constexpr double ZeroAreaTolerance = 1e-10; // of the squared diagonal
constexpr double ParallelTolerance = 1e-6;  // sine of the angle between plane normals
// The loop sizes (bounding-box diagonals) the four stages mesh, checked at both ends: past
// them squared lengths in the later stages underflow or overflow double precision.
constexpr double SmallestLoopSize = 1e-100;
constexpr double LargestLoopSize = 1e100;
/// Loops each thread takes at least: a few small loops are checked on one.
constexpr std::size_t LoopsPerThread = 64;

std::string Describe(const Vec3& p)
{
  std::ostringstream s;
  s.precision(10);
  s << "(" << p.x << ", " << p.y << ", " << p.z << ")";
  return s.str();
}

std::string LoopName(const InputLoop& loop, std::size_t i)
{
  std::ostringstream s;
  s << "loop " << i;
  if (loop.sourceCell >= 0)
  {
    s << " (input cell " << loop.sourceCell << ")";
  }
  return s.str();
}

std::string LoopName(const std::vector<InputLoop>& loops, std::size_t i)
{
  return LoopName(loops[i], i);
}

/// What BuildFaces learns about one loop before grouping.
struct LoopShape
{
  Vec3 unitNormal;
  Vec3 centroid;
  /// The loop's first point, on its plane, which the frame's origin is found from: a face
  /// in an axis-aligned plane has one coordinate the same at every point, exactly, which
  /// the centroid (rounded) may not have.
  Vec3 firstPoint;
  double area = 0.0;
  double diagonal = 0.0;
};

/// Loop `index` of the input, `loop`, checked and measured.
LoopShape CheckLoop(const InputLoop& loop, std::size_t index)
{
  const std::vector<Vec3>& pts = loop.points;
  const std::string name = LoopName(loop, index);
  if (pts.size() < 3)
  {
    throw InputError(name + " has " + std::to_string(pts.size()) +
      " points; a closed loop needs at least 3");
  }
  Vec3 low = pts[0];
  Vec3 high = pts[0];
  Vec3 sum;
  for (std::size_t i = 0; i < pts.size(); ++i)
  {
    const Vec3& p = pts[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
    {
      throw InputError(name + ", point " + std::to_string(i) + " has a non-finite coordinate " +
        Describe(p));
    }
    low = { std::min(low.x, p.x), std::min(low.y, p.y), std::min(low.z, p.z) };
    high = { std::max(high.x, p.x), std::max(high.y, p.y), std::max(high.z, p.z) };
    sum = sum + p;
  }
  LoopShape shape;
  // Lengths and areas measured on the loop scaled to a unit box: squared coordinates of a
  // face 1e-100 or 1e100 across would underflow to 0 or overflow to inf.
  const Vec3 box = high - low;
  const double extent = std::max({ box.x, box.y, box.z });
  const double unit = extent > 0.0 ? 1.0 / extent : 1.0;
  shape.diagonal = extent * Length(unit * box);
  shape.centroid = (1.0 / static_cast<double>(pts.size())) * sum;
  shape.firstPoint = pts[0];

  Vec3 newell;
  for (std::size_t i = 0; i < pts.size(); ++i)
  {
    const std::size_t next = (i + 1) % pts.size();
    const double gap = extent * Length(unit * (pts[next] - pts[i]));
    if (gap <= DuplicateTolerance * shape.diagonal)
    {
      std::ostringstream s;
      s << name << " has duplicate consecutive points " << i << " and " << next << " at "
        << Describe(pts[i]) << ": " << gap << " apart, within " << DuplicateTolerance
        << " of the loop's size " << shape.diagonal;
      throw InputError(s.str());
    }
    // Newell's method, relative to a point of the loop for accuracy far from the origin
    // (the first: along an axis-aligned normal the other components are then exactly 0).
    newell = newell + Cross(unit * (pts[i] - pts[0]), unit * (pts[next] - pts[0]));
  }
  if (!(shape.diagonal >= SmallestLoopSize && shape.diagonal <= LargestLoopSize))
  {
    std::ostringstream s;
    s << name << " is " << shape.diagonal << " across, outside the " << SmallestLoopSize << " to "
      << LargestLoopSize << " the stages can measure in double precision (squared lengths would "
      << "underflow or overflow): scale the input into that range";
    throw InputError(s.str());
  }
  const double unitArea = 0.5 * Length(newell);
  shape.area = unitArea * extent * extent;
  if (unitArea <= ZeroAreaTolerance * (unit * shape.diagonal) * (unit * shape.diagonal))
  {
    throw InputError(name + " encloses zero area: its points are collinear, it folds back "
                            "on itself, or it crosses itself so that its lobes cancel (a bow-tie)");
  }
  // Divided, not multiplied by the reciprocal: a normal along an axis is then exactly a
  // unit vector (c / |c| is 1, c * (1 / |c|) may be 1 - 2^-53), so that a face in an
  // axis-aligned plane keeps its coordinates exactly in every stage.
  const double newellLength = Length(newell);
  shape.unitNormal = { newell.x / newellLength, newell.y / newellLength, newell.z / newellLength };
  for (std::size_t i = 0; i < pts.size(); ++i)
  {
    const double offset = std::fabs(Dot(pts[i] - shape.centroid, shape.unitNormal));
    if (offset > PlanarityTolerance * shape.diagonal)
    {
      std::ostringstream s;
      s << name << " is not planar: point " << i << " " << Describe(pts[i]) << " is " << offset
        << " off the loop's plane";
      throw InputError(s.str());
    }
  }
  return shape;
}

PlaneFrame MakeFrame(const LoopShape& reference)
{
  PlaneFrame frame;
  frame.normal = reference.unitNormal;
  // The foot of the world origin on the plane: for axis-aligned planes the round trip
  // 3D -> 2D -> 3D is then exact.
  frame.origin = Dot(reference.firstPoint, frame.normal) * frame.normal;
  // u: the world axis least aligned with the normal, projected into the plane, so that a
  // face in the xy-plane keeps x and y as its 2D axes.
  const double ax = std::fabs(frame.normal.x);
  const double ay = std::fabs(frame.normal.y);
  const double az = std::fabs(frame.normal.z);
  Vec3 axis{ 1, 0, 0 };
  if (ay < ax && ay <= az)
  {
    axis = { 0, 1, 0 };
  }
  else if (az < ax && az < ay)
  {
    axis = { 0, 0, 1 };
  }
  const Vec3 inPlane = axis - Dot(axis, frame.normal) * frame.normal;
  frame.u = (1.0 / Length(inPlane)) * inPlane;
  frame.v = Cross(frame.normal, frame.u);
  return frame;
}

/// Loops that share one 2D frame: a plane (containment grouping) or a face id.
struct Cluster
{
  std::vector<std::size_t> members; ///< input loop indices, largest area first
  PlaneFrame frame;
};

bool SharesPlane(const LoopShape& reference, const LoopShape& other)
{
  const double sine = Length(Cross(reference.unitNormal, other.unitNormal));
  const double offset = std::fabs(Dot(other.centroid - reference.centroid, reference.unitNormal));
  return sine <= ParallelTolerance &&
    offset <= PlanarityTolerance * std::max(reference.diagonal, other.diagonal);
}

CgalPoint ToCgal(const Point2& p)
{
  return { p.x, p.y };
}

auto CgalBegin(const std::vector<Point2>& points)
{
  return boost::make_transform_iterator(points.begin(), &ToCgal);
}

auto CgalEnd(const std::vector<Point2>& points)
{
  return boost::make_transform_iterator(points.end(), &ToCgal);
}

CGAL::Bbox_2 BoundingBox(const std::vector<Point2>& points)
{
  return CGAL::bbox_2(CgalBegin(points), CgalEnd(points));
}

/// Segment i of a loop: from its point i to the next.
Kernel::Segment_2 SegmentOf(const std::vector<Point2>& loop, std::size_t i)
{
  return { ToCgal(loop[i]), ToCgal(loop[(i + 1) % loop.size()]) };
}

CGAL::Bbox_2 SegmentBox(const std::vector<Point2>& loop, std::size_t i)
{
  return ToCgal(loop[i]).bbox() + ToCgal(loop[(i + 1) % loop.size()]).bbox();
}

/// A segment of one of the loops searched for crossings: the loop's place among them, and
/// the segment's first vertex.
struct SegmentRef
{
  std::size_t member;
  std::size_t start;
};

/// The first two touching segments CGAL's box search meets among the given loops' segments
/// (of each loop only those whose box meets its `reaches` box, where given), or none.
/// Consecutive segments of one loop share a vertex: there only a fold-back counts. With
/// `acrossLoopsOnly`, pairs within one loop are skipped (those loops are known simple).
std::optional<std::pair<SegmentRef, SegmentRef>> FirstCrossing(
  const std::vector<const std::vector<Point2>*>& polygons, bool acrossLoopsOnly,
  const std::vector<CGAL::Bbox_2>* reaches)
{
  // A box's info is a segment's global index; `firstSegment` maps it back to its loop.
  std::vector<std::size_t> firstSegment{ 0 };
  for (const std::vector<Point2>* poly : polygons)
  {
    firstSegment.push_back(firstSegment.back() + poly->size());
  }
  auto segmentRef = [&](std::size_t global) {
    const auto next = std::upper_bound(firstSegment.begin(), firstSegment.end(), global);
    const std::size_t member = static_cast<std::size_t>(next - firstSegment.begin()) - 1;
    return SegmentRef{ member, global - firstSegment[member] };
  };
  std::vector<IndexBox> boxes;
  boxes.reserve(reaches ? 0 : firstSegment.back());
  for (std::size_t m = 0; m < polygons.size(); ++m)
  {
    const std::vector<Point2>& poly = *polygons[m];
    if (reaches && (*reaches)[m] == CGAL::Bbox_2())
    {
      continue; // an empty reach: none of its segments can meet another loop's
    }
    for (std::size_t i = 0; i < poly.size(); ++i)
    {
      const CGAL::Bbox_2 box = SegmentBox(poly, i);
      if (!reaches || CGAL::do_overlap(box, (*reaches)[m]))
      {
        boxes.emplace_back(box, firstSegment[m] + i);
      }
    }
  }

  // Thrown to end the search at the first crossing.
  struct Found
  {
    SegmentRef s;
    SegmentRef t;
  };
  auto check = [&](const IndexBox& boxA, const IndexBox& boxB) {
    SegmentRef s = segmentRef(boxA.info());
    SegmentRef t = segmentRef(boxB.info());
    if (s.member == t.member)
    {
      if (acrossLoopsOnly)
      {
        return;
      }
      const std::vector<Point2>& poly = *polygons[s.member];
      const std::size_t n = poly.size();
      if (t.start < s.start)
      {
        std::swap(s, t);
      }
      const bool consecutive = t.start == s.start + 1;
      const bool wrapping = s.start == 0 && t.start == n - 1;
      if (consecutive || wrapping)
      {
        // Consecutive edges p-q, q-r share q: an error only when r folds back onto p-q.
        const std::size_t pi = wrapping ? n - 1 : s.start;
        const CgalPoint p = ToCgal(poly[pi]);
        const CgalPoint q = ToCgal(poly[(pi + 1) % n]);
        const CgalPoint r = ToCgal(poly[(pi + 2) % n]);
        if (CGAL::collinear(p, q, r) && !CGAL::collinear_are_ordered_along_line(p, q, r))
        {
          throw Found{ s, t };
        }
        return;
      }
    }
    const Kernel::Segment_2 a = SegmentOf(*polygons[s.member], s.start);
    if (CGAL::do_intersect(a, SegmentOf(*polygons[t.member], t.start)))
    {
      throw Found{ s, t };
    }
  };
  try
  {
    CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), check);
  }
  catch (const Found& found)
  {
    return std::make_pair(found.s, found.t);
  }
  return std::nullopt;
}

/// Throws InputError naming FirstCrossing's two segments among the given loops (in
/// `frame`'s plane), if any, and where they meet, in the input's own coordinates (the
/// plane's axes turn with the loops: a clockwise face's run the other way up).
void ReportCrossing(const std::function<std::string(std::size_t)>& loopName,
  const std::vector<const std::vector<Point2>*>& polygons, const PlaneFrame& frame, bool acrossLoopsOnly)
{
  const auto crossing = FirstCrossing(polygons, acrossLoopsOnly, nullptr);
  if (!crossing)
  {
    return;
  }
  const auto [s, t] = *crossing;
  // Where they meet (where an overlap starts), not where one of them starts.
  const Kernel::Segment_2 a = SegmentOf(*polygons[s.member], s.start);
  const Kernel::Segment_2 b = SegmentOf(*polygons[t.member], t.start);
  CgalPoint at = a.source();
  if (const auto meeting = CGAL::intersection(a, b))
  {
    if (const auto* point = boost::get<CgalPoint>(&*meeting))
    {
      at = *point;
    }
    else if (const auto* overlap = boost::get<Kernel::Segment_2>(&*meeting))
    {
      at = overlap->source();
    }
  }
  const Vec3 meeting = frame.ToSpace({ at.x(), at.y() });
  std::ostringstream place;
  place << "at (" << meeting.x << ", " << meeting.y << ", " << meeting.z << ")";
  const std::string where = place.str();
  const std::string first = loopName(s.member);
  if (s.member == t.member)
  {
    throw InputError(first + " intersects itself: its edges " + std::to_string(s.start) + " and " +
      std::to_string(t.start) + " touch or cross " + where);
  }
  throw InputError(first + " and " + loopName(t.member) + " touch or cross (edge " +
    std::to_string(s.start) + " and edge " + std::to_string(t.start) + ") " + where);
}

/// Which loops' bounding boxes overlap another loop's (the pairs, by index), which of them
/// hold or lie in another's (the loops that may nest), and which hold another's (the loops
/// that may enclose).
struct BoxOverlaps
{
  std::vector<bool> overlapping;
  std::vector<bool> nestable;
  std::vector<bool> holding;
  std::vector<std::pair<std::size_t, std::size_t>> pairs;

  explicit BoxOverlaps(const std::vector<CGAL::Bbox_2>& bounds)
    : overlapping(bounds.size(), false)
    , nestable(bounds.size(), false)
    , holding(bounds.size(), false)
  {
    std::vector<IndexBox> loopBoxes;
    loopBoxes.reserve(bounds.size());
    for (std::size_t m = 0; m < bounds.size(); ++m)
    {
      loopBoxes.emplace_back(bounds[m], m);
    }
    CGAL::box_self_intersection_d(
      loopBoxes.begin(), loopBoxes.end(), [&](const IndexBox& a, const IndexBox& b) {
        this->overlapping[a.info()] = true;
        this->overlapping[b.info()] = true;
        this->pairs.emplace_back(a.info(), b.info());
        const CGAL::Bbox_2 both = a.bbox() + b.bbox();
        if (both == a.bbox() || both == b.bbox())
        {
          this->nestable[a.info()] = true;
          this->nestable[b.info()] = true;
          this->holding[a.info()] = this->holding[a.info()] || both == a.bbox();
          this->holding[b.info()] = this->holding[b.info()] || both == b.bbox();
        }
      });
  }
};

/// Throws when a loop, at `poly` in `frame`'s plane, is not simple; name() names it (asked
/// then only: most loops are simple).
template <typename Name>
void CheckSimple(const Name& name, const std::vector<Point2>& poly, const PlaneFrame& frame)
{
  // CGAL's sweep decides simplicity with little memory; the box search that names the
  // offending edges runs only when a loop is not simple.
  // A random-access copy made in one allocation: is_simple_2 copies its input, and would
  // grow that copy step by step from a transforming iterator.
  std::vector<CgalPoint> points;
  points.reserve(poly.size());
  std::transform(poly.begin(), poly.end(), std::back_inserter(points), &ToCgal);
  if (!CGAL::is_simple_2(points.begin(), points.end(), Kernel()))
  {
    ReportCrossing([&name](std::size_t) { return name(); }, { &poly }, frame, false);
    throw InputError(name() + " is not a simple polygon");
  }
}

/// Per loop of the cluster, a box that holds every segment of it that can meet a segment
/// of another loop (empty where none can): the union of its box's common parts with the
/// boxes of the loops whose boxes overlap it, then the same of the boxes around the
/// segments those hold, once more. A plate's rim far from every hole so drops out of the
/// search for crossings, and then so do the holes near no other hole.
std::vector<CGAL::Bbox_2> CrossingReaches(const std::vector<std::size_t>& members,
  const std::vector<std::vector<Point2>>& planar, const std::vector<CGAL::Bbox_2>& bounds,
  const BoxOverlaps& overlaps)
{
  std::vector<CGAL::Bbox_2> around = bounds;
  std::vector<CGAL::Bbox_2> reaches(members.size());
  for (int round = 0; round < 2; ++round)
  {
    std::fill(reaches.begin(), reaches.end(), CGAL::Bbox_2());
    for (const auto& [a, b] : overlaps.pairs)
    {
      if (CGAL::do_overlap(around[a], around[b]))
      {
        const CGAL::Bbox_2 common(std::max(around[a].xmin(), around[b].xmin()),
          std::max(around[a].ymin(), around[b].ymin()), std::min(around[a].xmax(), around[b].xmax()),
          std::min(around[a].ymax(), around[b].ymax()));
        reaches[a] += common;
        reaches[b] += common;
      }
    }
    for (std::size_t m = 0; m < members.size(); ++m)
    {
      around[m] = CGAL::Bbox_2();
      if (reaches[m] == CGAL::Bbox_2())
      {
        continue;
      }
      const std::vector<Point2>& poly = planar[members[m]];
      for (std::size_t i = 0; i < poly.size(); ++i)
      {
        const CGAL::Bbox_2 box = SegmentBox(poly, i);
        if (CGAL::do_overlap(box, reaches[m]))
        {
          around[m] += box;
        }
      }
    }
  }
  return reaches;
}

/// Throws when a loop of the cluster is not simple or two of its loops touch or cross; a
/// loop alone in its cluster goes to `deferred` instead of being checked, where given.
void CheckCrossings(const std::vector<InputLoop>& loops, const std::vector<std::size_t>& members,
  const std::vector<std::vector<Point2>>& planar, const PlaneFrame& frame,
  const std::vector<CGAL::Bbox_2>& bounds, const BoxOverlaps& overlaps, SimplicityChecks* deferred,
  unsigned threads)
{
  if (deferred && members.size() == 1)
  {
    deferred->pending.push_back({ LoopName(loops, members[0]), frame, planar[members[0]] });
    return;
  }
  // Across loops: only loops whose bounding boxes overlap another's can touch, and only
  // with their segments in their reaches.
  std::vector<std::size_t> candidates;
  std::vector<const std::vector<Point2>*> polygons;
  std::vector<CGAL::Bbox_2> candidateReaches;
  if (!overlaps.pairs.empty())
  {
    const std::vector<CGAL::Bbox_2> reaches = CrossingReaches(members, planar, bounds, overlaps);
    for (std::size_t m = 0; m < members.size(); ++m)
    {
      if (overlaps.overlapping[m])
      {
        candidates.push_back(members[m]);
        polygons.push_back(&planar[members[m]]);
        candidateReaches.push_back(reaches[m]);
      }
    }
  }
  // Item 0 looks for a crossing in the reaches, the others check one loop each for
  // simplicity (the search does not need the loops simple): the lowest item's error, the
  // first loop not simple, comes first. Where loops may touch, the search has a thread
  // beside the checks even for few loops: it can take as long as they do (loops that
  // crowd one another).
  bool loopsTouch = false;
  const std::size_t threadCount = std::max(ThreadCount(threads, members.size(), LoopsPerThread),
    candidates.empty() ? std::size_t{ 1 } : ThreadCount(threads, 2, 1));
  ForEachItem(members.size() + 1, threadCount, [&](std::size_t, std::size_t item) {
    if (item == 0)
    {
      loopsTouch = !candidates.empty() && FirstCrossing(polygons, true, &candidateReaches).has_value();
      return;
    }
    const std::size_t m = item - 1;
    CheckSimple([&] { return LoopName(loops, members[m]); }, planar[members[m]], frame);
  }, [](std::size_t) {});
  if (loopsTouch)
  {
    // Named from the search over all their segments: the crossing it has always named.
    ReportCrossing([&](std::size_t m) { return LoopName(loops, candidates[m]); }, polygons, frame, true);
  }
}

/// Appends a chain's values after its first, which repeats the loop's last (backwards:
/// before its last).
template <typename Value>
void AppendPiece(std::vector<Value>& loop, const std::vector<Value>& piece, bool backwards)
{
  if (backwards)
  {
    loop.insert(loop.end(), piece.rbegin() + 1, piece.rend());
  }
  else
  {
    loop.insert(loop.end(), piece.begin() + 1, piece.end());
  }
}

} // namespace

void SimplicityChecks::Run() const
{
  for (const Loop& loop : this->pending)
  {
    CheckSimple([&loop] { return loop.name; }, loop.points, loop.frame);
  }
}

PlaneFrame FrameOfLoop(const InputLoop& loop)
{
  return MakeFrame(CheckLoop(loop, 0));
}

std::vector<InputLoop> JoinChains(const std::vector<InputChain>& chains)
{
  using Key = std::array<double, 3>;
  auto key = [](const Vec3& p) { return Key{ p.x, p.y, p.z }; };
  auto cellName = [&](std::size_t c) { return "input cell " + std::to_string(chains[c].sourceCell); };
  // Each end point, with the chain ends that meet there (chain index, whether its back end).
  std::map<Key, std::vector<std::pair<std::size_t, bool>>> ends;
  for (std::size_t c = 0; c < chains.size(); ++c)
  {
    if (chains[c].points.size() < 2)
    {
      throw InputError(cellName(c) + " is a polyline of fewer than 2 points");
    }
    ends[key(chains[c].points.front())].emplace_back(c, false);
    ends[key(chains[c].points.back())].emplace_back(c, true);
  }
  for (const auto& meeting : ends)
  {
    if (meeting.second.size() > 2)
    {
      const Vec3 at{ meeting.first[0], meeting.first[1], meeting.first[2] };
      throw InputError(std::to_string(meeting.second.size()) + " open polylines (" +
        cellName(meeting.second[0].first) + ", " + cellName(meeting.second[1].first) +
        ", ...) meet at " + Describe(at) + ": a face boundary cannot branch");
    }
  }

  const bool withIds = std::all_of(chains.begin(), chains.end(),
    [](const InputChain& chain) { return chain.pointIds.size() == chain.points.size(); });
  std::vector<bool> used(chains.size(), false);
  std::vector<InputLoop> loops;
  for (std::size_t first = 0; first < chains.size(); ++first)
  {
    if (used[first])
    {
      continue;
    }
    used[first] = true;
    InputLoop loop;
    loop.sourceCell = chains[first].sourceCell;
    loop.faceId = chains[first].faceId;
    loop.points = chains[first].points;
    loop.pointIds = chains[first].pointIds;
    // Each segment keeps its cell: stage 4 reads per-edge sizes and counts by it.
    loop.segmentCells.assign(loop.points.size() - 1, chains[first].sourceCell);
    std::size_t current = first;
    while (!(loop.points.size() > 2 && key(loop.points.back()) == key(loop.points.front())))
    {
      const auto& meeting = ends.at(key(loop.points.back()));
      const auto next = std::find_if(meeting.begin(), meeting.end(),
        [&](const std::pair<std::size_t, bool>& end) { return !used[end.first]; });
      if (next == meeting.end())
      {
        throw InputError(cellName(current) + " is an open polyline: its end " +
          Describe(loop.points.back()) + " meets no other polyline, so the loop it starts at " +
          Describe(loop.points.front()) + " does not close");
      }
      current = next->first;
      used[current] = true;
      if (chains[current].faceId != loop.faceId)
      {
        throw InputError(cellName(current) + " and " + cellName(first) +
          " join into one loop but have different FaceId values");
      }
      const std::vector<Vec3>& piece = chains[current].points;
      loop.segmentCells.insert(
        loop.segmentCells.end(), piece.size() - 1, chains[current].sourceCell);
      // Skip the shared end point; walk the chain backwards when its back end meets ours.
      AppendPiece(loop.points, piece, next->second);
      if (withIds)
      {
        AppendPiece(loop.pointIds, chains[current].pointIds, next->second);
      }
    }
    loop.points.pop_back(); // the closing point repeats the first
    if (withIds)
    {
      loop.pointIds.pop_back();
    }
    else
    {
      loop.pointIds.clear();
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

namespace
{

/// The diagonal of the smallest rectangle enclosing `hull`, the convex hull of `points`.
double MinimumRectangleDiagonal(const std::vector<CgalPoint>& points, const std::vector<CgalPoint>& hull)
{
  if (hull.size() < 3)
  {
    const auto extremes = std::minmax_element(points.begin(), points.end());
    return points.empty() ? 0.0 : std::sqrt(CGAL::squared_distance(*extremes.first, *extremes.second));
  }
  std::vector<Kernel::Point_2> rectangle;
  CGAL::min_rectangle_2(hull.begin(), hull.end(), std::back_inserter(rectangle));
  return std::sqrt(CGAL::squared_distance(rectangle[0], rectangle[2]));
}

/// Melkman's convex hull of a simple polygon's vertices, in linear time: a deque whose two
/// ends are the last vertex added, each new vertex outside the hull so far popping the
/// vertices it hides from both ends. Then, as CGAL::convex_hull_2 gives it: no vertex
/// collinear with its neighbours, counter-clockwise from the least vertex (by x, then y).
/// Empty where the polygon's vertices are all collinear.
std::vector<CgalPoint> HullOfSimplePolygon(const std::vector<CgalPoint>& points)
{
  const std::size_t n = points.size();
  // The first vertex off the line of the first two: those before it lie on that line.
  std::size_t k = 2;
  while (k < n && CGAL::orientation(points[0], points[1], points[k]) == CGAL::COLLINEAR)
  {
    ++k;
  }
  if (k >= n)
  {
    return {};
  }
  // The deque in a vector of 2n + 1 slots, its bottom at `bottom` and its top at `top`.
  std::vector<CgalPoint> deque(2 * n + 1);
  std::size_t bottom = n;
  std::size_t top = n + 3;
  const bool leftTurn = CGAL::orientation(points[0], points[k - 1], points[k]) == CGAL::LEFT_TURN;
  deque[n] = points[k];
  deque[n + 1] = leftTurn ? points[0] : points[k - 1];
  deque[n + 2] = leftTurn ? points[k - 1] : points[0];
  deque[n + 3] = points[k];
  for (std::size_t i = k + 1; i < n; ++i)
  {
    const CgalPoint& p = points[i];
    if (CGAL::orientation(deque[top - 1], deque[top], p) == CGAL::LEFT_TURN &&
      CGAL::orientation(deque[bottom], deque[bottom + 1], p) == CGAL::LEFT_TURN)
    {
      continue; // inside the hull so far
    }
    while (CGAL::orientation(deque[top - 1], deque[top], p) != CGAL::LEFT_TURN)
    {
      --top;
    }
    deque[++top] = p;
    while (CGAL::orientation(p, deque[bottom], deque[bottom + 1]) != CGAL::LEFT_TURN)
    {
      ++bottom;
    }
    deque[--bottom] = p;
  }
  // The cycle deque[bottom, top), counter-clockwise, without collinear vertices (the first
  // vertices, kept from the start, may lie inside an edge of the hull).
  std::vector<CgalPoint> hull;
  hull.reserve(top - bottom);
  for (std::size_t i = bottom; i < top; ++i)
  {
    while (hull.size() >= 2 && CGAL::orientation(hull[hull.size() - 2], hull.back(), deque[i]) != CGAL::LEFT_TURN)
    {
      hull.pop_back();
    }
    hull.push_back(deque[i]);
  }
  // Where the cycle closes, its first vertices may be collinear with the last.
  std::size_t first = 0;
  for (bool changed = true; changed && hull.size() - first >= 3;)
  {
    changed = false;
    if (CGAL::orientation(hull[hull.size() - 2], hull.back(), hull[first]) != CGAL::LEFT_TURN)
    {
      hull.pop_back();
      changed = true;
    }
    else if (CGAL::orientation(hull.back(), hull[first], hull[first + 1]) != CGAL::LEFT_TURN)
    {
      ++first;
      changed = true;
    }
  }
  hull.erase(hull.begin(), hull.begin() + static_cast<std::ptrdiff_t>(first));
  std::rotate(hull.begin(), std::min_element(hull.begin(), hull.end()), hull.end());
  return hull;
}

} // namespace

double CharacteristicLength(const std::vector<Point2>& points)
{
  std::vector<CgalPoint> cgalPoints;
  cgalPoints.reserve(points.size());
  std::transform(points.begin(), points.end(), std::back_inserter(cgalPoints), &ToCgal);
  std::vector<CgalPoint> hull;
  CGAL::convex_hull_2(cgalPoints.begin(), cgalPoints.end(), std::back_inserter(hull));
  return MinimumRectangleDiagonal(cgalPoints, hull);
}

double CharacteristicLengthOfLoop(const std::vector<Point2>& loop)
{
  std::vector<CgalPoint> cgalPoints;
  cgalPoints.reserve(loop.size());
  std::transform(loop.begin(), loop.end(), std::back_inserter(cgalPoints), &ToCgal);
  return MinimumRectangleDiagonal(cgalPoints, HullOfSimplePolygon(cgalPoints));
}

double TwiceSignedArea(const std::vector<Point2>& points)
{
  double twiceArea = 0.0;
  const Point2 reference = points.front();
  for (std::size_t i = 1; i + 1 < points.size(); ++i)
  {
    twiceArea += Cross(points[i] - reference, points[i + 1] - reference);
  }
  return twiceArea;
}

std::vector<Face> BuildFaces(const std::vector<InputLoop>& loops, bool groupByFaceId,
  const ProgressCallback& progress, unsigned threads, SimplicityChecks* deferred)
{
  if (deferred)
  {
    deferred->pending.clear();
  }
  if (loops.empty())
  {
    throw InputError("the input has no loops: give closed polylines or polygon cells");
  }
  // Each chunk stops at its first bad loop, so the error is the first a loop-by-loop pass meets.
  const std::size_t loopThreads = ThreadCount(threads, loops.size(), LoopsPerThread);
  std::vector<LoopShape> shapes(loops.size());
  ForEachChunk(loops.size(), loopThreads, [&](std::size_t, std::size_t first, std::size_t last) {
    for (std::size_t i = first; i < last; ++i)
    {
      shapes[i] = CheckLoop(loops[i], i);
    }
  });
  ReportProgress(progress, 0.2);

  std::vector<std::size_t> bySize(loops.size());
  std::iota(bySize.begin(), bySize.end(), 0);
  std::stable_sort(bySize.begin(), bySize.end(),
    [&](std::size_t a, std::size_t b) { return shapes[a].area > shapes[b].area; });

  std::vector<Cluster> clusters;
  if (groupByFaceId)
  {
    std::map<long long, std::size_t> clusterOfFace;
    for (std::size_t i : bySize)
    {
      auto inserted = clusterOfFace.emplace(loops[i].faceId, clusters.size());
      if (inserted.second)
      {
        clusters.push_back({ { i }, MakeFrame(shapes[i]) });
        continue;
      }
      Cluster& cluster = clusters[inserted.first->second];
      const std::size_t outer = cluster.members.front();
      if (!SharesPlane(shapes[outer], shapes[i]))
      {
        throw InputError(LoopName(loops, i) + " of face " + std::to_string(loops[i].faceId) +
          " does not lie in the plane of the face's outer " + LoopName(loops, outer));
      }
      cluster.members.push_back(i);
    }
  }
  else
  {
    for (std::size_t i : bySize)
    {
      auto home = std::find_if(clusters.begin(), clusters.end(),
        [&](const Cluster& c) { return SharesPlane(shapes[c.members.front()], shapes[i]); });
      if (home == clusters.end())
      {
        clusters.push_back({ { i }, MakeFrame(shapes[i]) });
      }
      else
      {
        home->members.push_back(i);
      }
    }
  }

  struct FaceDraft
  {
    std::size_t outer;
    std::vector<std::size_t> holes;
    const PlaneFrame* frame;
  };
  std::vector<FaceDraft> drafts;
  std::vector<std::vector<Point2>> planar(loops.size());

  // A deferred loop's error comes before what the clusters after it throw, as without
  // deferring.
  try
  {
    for (std::size_t c = 0; c < clusters.size(); ++c)
    {
      const Cluster& cluster = clusters[c];
      const std::vector<std::size_t>& members = cluster.members;
      std::vector<CGAL::Bbox_2> bounds(members.size());
      ForEachChunk(members.size(), ThreadCount(threads, members.size(), LoopsPerThread),
        [&](std::size_t, std::size_t first, std::size_t last) {
          for (std::size_t m = first; m < last; ++m)
          {
            std::vector<Point2>& pts = planar[members[m]];
            pts.reserve(loops[members[m]].points.size());
            for (const Vec3& p : loops[members[m]].points)
            {
              pts.push_back(cluster.frame.ToPlane(p));
            }
            bounds[m] = BoundingBox(pts);
          }
        });
      const BoxOverlaps overlaps(bounds);
      CheckCrossings(loops, members, planar, cluster.frame, bounds, overlaps, deferred, threads);

      // Containment, among the loops whose bounding box holds or lies in another's: the
      // innermost loop around each (`enclosing`, members' indices), from one sweep.
      std::vector<std::size_t> sweptMembers;
      std::vector<const std::vector<Point2>*> sweptLoops;
      std::vector<bool> mayEnclose;
      for (std::size_t m = 0; m < members.size(); ++m)
      {
        if (overlaps.nestable[m])
        {
          sweptMembers.push_back(m);
          sweptLoops.push_back(&planar[members[m]]);
          mayEnclose.push_back(overlaps.holding[m]);
        }
      }
      std::vector<std::size_t> enclosing(members.size(), NoEnclosingLoop);
      std::vector<std::size_t> depth(members.size(), 0);
      const LoopNesting nesting = NestLoops(sweptLoops, mayEnclose);
      for (std::size_t i = 0; i < sweptMembers.size(); ++i)
      {
        if (nesting.enclosing[i] != NoEnclosingLoop)
        {
          enclosing[sweptMembers[i]] = sweptMembers[nesting.enclosing[i]];
          depth[sweptMembers[i]] = nesting.depth[i];
        }
      }

      if (groupByFaceId)
      {
        // members[0] is the largest loop: the outer loop; all others must be its holes.
        FaceDraft draft{ members[0], {}, &cluster.frame };
        for (std::size_t m = 1; m < members.size(); ++m)
        {
          const std::string face = " of face " + std::to_string(loops[members[m]].faceId);
          // The outer loop is the largest, so no hole encloses it: a loop lies inside it
          // exactly when it is among the loop's enclosing loops.
          std::size_t around = enclosing[m];
          while (around != NoEnclosingLoop && around != 0)
          {
            around = enclosing[around];
          }
          if (around == NoEnclosingLoop)
          {
            throw InputError(LoopName(loops, members[m]) + face +
              " is a hole outside every outer loop: it lies outside the face's outer " +
              LoopName(loops, members[0]));
          }
          if (enclosing[m] != 0)
          {
            throw InputError(LoopName(loops, members[m]) + face + " lies inside the hole " +
              LoopName(loops, members[enclosing[m]]) + ": an island needs a FaceId of its own");
          }
          draft.holes.push_back(members[m]);
        }
        drafts.push_back(draft);
      }
      else
      {
        // Even nesting depth: an outer loop; odd: a hole of its enclosing loop.
        std::vector<std::size_t> draftOf(members.size(), 0);
        std::vector<std::size_t> order(members.size());
        std::iota(order.begin(), order.end(), 0);
        std::stable_sort(
          order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return depth[a] < depth[b]; });
        for (std::size_t m : order)
        {
          if (depth[m] % 2 == 0)
          {
            draftOf[m] = drafts.size();
            drafts.push_back({ members[m], {}, &cluster.frame });
            continue;
          }
          drafts[draftOf[enclosing[m]]].holes.push_back(members[m]);
        }
      }
      ReportProgress(progress, 0.2 + 0.8 * static_cast<double>(c + 1) / clusters.size());
    }
  }
  catch (...)
  {
    if (deferred)
    {
      deferred->Run();
    }
    throw;
  }

  // Faces in the order of their outer loops in the input, holes in input order.
  std::stable_sort(drafts.begin(), drafts.end(),
    [](const FaceDraft& a, const FaceDraft& b) { return a.outer < b.outer; });
  std::vector<Face> faces(drafts.size());
  const std::size_t draftThreads = ThreadCount(threads, drafts.size(), LoopsPerThread);
  ForEachItem(drafts.size(), draftThreads, [&](std::size_t, std::size_t d) {
    FaceDraft& draft = drafts[d];
    std::sort(draft.holes.begin(), draft.holes.end());
    Face& face = faces[d];
    face.faceId = groupByFaceId ? loops[draft.outer].faceId : static_cast<long long>(d);
    face.frame = *draft.frame;
    auto addLoop = [&](std::size_t index, bool isHole) {
      FaceLoop loop{ index, isHole, std::move(planar[index]) };
      const bool counterClockwise = TwiceSignedArea(loop.points) > 0.0;
      if (counterClockwise == isHole)
      {
        // Reverse but keep the first point first.
        std::reverse(loop.points.begin() + 1, loop.points.end());
        loop.reversed = true;
      }
      face.loops.push_back(std::move(loop));
    };
    addLoop(draft.outer, false);
    for (std::size_t hole : draft.holes)
    {
      addLoop(hole, true);
    }
  }, [](std::size_t) {});
  return faces;
}

PlaceNamer PlacesOf(const PlaneFrame& frame)
{
  return [frame](Point2 p) { return Describe(frame.ToSpace(p)); };
}

} // namespace ags
