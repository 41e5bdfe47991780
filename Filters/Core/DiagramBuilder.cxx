// SPDX-License-Identifier: GPL-3.0-or-later
#include "DiagramBuilder.h"

#include "Release.h"
#include "StoppedLines.h"
#include "Threads.h"

#include <algorithm>
#include <numeric>
#include <set>

namespace ags
{
namespace diagram
{
namespace
{

/// |cos| of the angle between two directions.
double AbsCos(Point2 u, Point2 v)
{
  return std::fabs(Dot(Unit(u), Unit(v)));
}

// Nodes per thread at least for the set-up: a node's takes far less than a search.
constexpr std::size_t NodesPerThread = 4096;
// Segments per thread at least for the segment tree's reaches (a few ms of work).
constexpr std::size_t SegmentsPerThread = 1 << 15;
// Nodes between progress reports (and abort checks) of the set-up: a few ms.
constexpr std::size_t NodesPerReport = 1 << 15;

} // namespace

DiagramBuilder::DiagramBuilder(const MarkedFace& face, const NotchDiagramOptions& options,
  const std::vector<bool>& frozenLoops, const std::vector<FrozenEdge>& frozenEdges,
  const ProgressCallback& progress)
  : Options(options)
  , Progress(progress)
  , PlaceName(PlacesOf(face.frame))
  , Edges(face, frozenLoops, frozenEdges, [&progress](double) { ReportProgress(progress, 0.02); },
      options.threads)
  , MaxResolvedAngle(180.0 + options.splitAngleTolerance)
  , MinEndDistance(options.minEdgeEndDistance < 0 ? options.elementSize : options.minEdgeEndDistance)
  , Tree(std::vector<Segment2>())
{
  const std::size_t nodes = this->Edges.NodeCount();
  this->ReflexSlot.resize(nodes);
  for (std::size_t g = 0; g < nodes; ++g)
  {
    if (IsReflexKind(this->Edges.Node(g).kind))
    {
      this->ReflexSlot[g] = static_cast<std::uint32_t>(this->Reflex.size());
      this->Reflex.push_back(g);
    }
  }
  this->UnitSectors.resize(this->Reflex.size());
  this->Rays.resize(this->Reflex.size());
  this->UnitEdges.resize(nodes);
  this->Wedges.resize(nodes);
  // Each node on its own (trigonometry per node), in blocks taken by the threads the search
  // will use. The segment tree's build is serial: the calling thread builds it before its
  // first block, while the others take blocks (at 10^6 vertices each takes about 0.1 s). It
  // is built where the calling thread reports, so that an abort in it starts no more blocks.
  bool treeBuilt = false;
  const auto buildTree = [&] {
    this->Tree = SegmentTree(
      this->Edges.AllSegments(), [&progress](double built) { ReportProgress(progress, 0.02 + 0.05 * built); });
    treeBuilt = true;
  };
  ChunkProgress nodeProgress(progress, 0.07, 0.09, NodesPerReport);
  ForEachBlock(nodes, ThreadCount(options.threads, nodes, NodesPerThread), NodesPerReport,
    [this](std::size_t, std::size_t first, std::size_t last) {
      for (std::size_t g = first; g < last; ++g)
      {
        if (IsReflexKind(this->Edges.Node(g).kind))
        {
          this->UnitSectors[this->ReflexSlot[g]] = this->UnitSector(g);
          this->Rays[this->ReflexSlot[g]] = this->RaysOfSector(g);
        }
        // Turns from the next edge, as pseudo-angles: to the previous edge, and the range
        // that leaves both angles at most MaxResolvedAngle.
        const double phi = this->Edges.AngleAt(g);
        const auto edges = this->Edges.EdgesAt(g);
        this->UnitEdges[g] = { Unit(edges.first), Unit(edges.second) };
        this->Wedges[g] = { PseudoAngle(edges.second, edges.first),
          phi > this->MaxResolvedAngle ? PseudoAngleOfDegrees(phi - this->MaxResolvedAngle) : 0.0,
          PseudoAngleOfDegrees(std::min(phi, this->MaxResolvedAngle)) };
      }
    },
    [&](std::size_t thread, std::size_t done) {
      if (thread == 0 && !treeBuilt)
      {
        buildTree();
      }
      nodeProgress.Step(thread, done, nodes);
    });
  if (!treeBuilt)
  {
    buildTree(); // the other threads finished every block before the calling one reported
  }
  this->Tree.AddReaches([this](std::size_t s) { return this->ReachOfSegment(s); },
    [&progress](double) { ReportProgress(progress, 0.09); },
    ThreadCount(options.threads, nodes, SegmentsPerThread));
}

std::pair<Point2, Point2> DiagramBuilder::UnitSector(std::size_t g) const
{
  const double phi = this->Edges.AngleAt(g);
  const double low = std::max(0.0, phi - this->MaxResolvedAngle);
  const double high = std::min(phi, this->MaxResolvedAngle);
  const Point2 next = this->Edges.EdgesAt(g).second;
  const double base = Degrees(Atan2(next.y, next.x));
  Point2 boxLow{ 0.0, 0.0 };
  Point2 boxHigh{ 0.0, 0.0 };
  auto include = [&](double degrees) {
    const double r = degrees * Pi / 180.0;
    const Point2 p = CosSin(r);
    boxLow = { std::min(boxLow.x, p.x), std::min(boxLow.y, p.y) };
    boxHigh = { std::max(boxHigh.x, p.x), std::max(boxHigh.y, p.y) };
  };
  include(base + low);
  include(base + high);
  // The axis directions inside the sector reach farthest.
  for (double axis = std::ceil((base + low) / 90.0) * 90.0; axis < base + high; axis += 90.0)
  {
    include(axis);
  }
  return { boxLow, boxHigh };
}

DiagramBuilder::SectorRays DiagramBuilder::RaysOfSector(std::size_t g) const
{
  const double phi = this->Edges.AngleAt(g);
  const double low = std::max(0.0, phi - this->MaxResolvedAngle);
  const double high = std::min(phi, this->MaxResolvedAngle);
  const Point2 next = this->Edges.EdgesAt(g).second;
  const double base = Atan2(next.y, next.x);
  const double first = base + low * Pi / 180.0;
  const double last = base + high * Pi / 180.0;
  return { CosSin(first), CosSin(last), high - low <= 180.0 };
}

SegmentTree::Reach DiagramBuilder::ReachOfSegment(std::size_t s) const
{
  SegmentTree::Reach reach;
  const Segment2& segment = this->Edges.Segment(s);
  const Segment2 box = BoxOf(segment);
  reach.low = box.a;
  reach.high = box.b;
  // At a node far end, |cos| to its two edges sums to at least |sin| of the angle between
  // them, whatever the line's direction (with a margin over rounding).
  const auto addNode = [&](std::size_t node) {
    const Point2 p = this->Edges.Position(node);
    reach.low = { std::min(reach.low.x, p.x), std::min(reach.low.y, p.y) };
    reach.high = { std::max(reach.high.x, p.x), std::max(reach.high.y, p.y) };
    const auto edges = this->Edges.EdgesAt(node);
    reach.endTermFloor =
      std::min(reach.endTermFloor, std::max(0.0, std::fabs(Cross(Unit(edges.first), Unit(edges.second))) - 1e-9));
  };
  // The nodes CandidatesOfSegment may take: s itself as a reflex vertex, a foot on a
  // vertex at either end, and the ends of the edge where a foot may not be a pair vertex.
  for (const std::size_t node : { s, this->Edges.Next(s) })
  {
    if (IsVertexKind(this->Edges.Node(node).kind))
    {
      addNode(node);
    }
  }
  if (this->Edges.EdgeHasEndsAt(s))
  {
    addNode(this->Edges.EdgeFirstNode(s));
    addNode(this->Edges.EdgeLastNode(s));
  }
  const Point2 d = segment.b - segment.a;
  reach.normals = SegmentTree::DirectionBit({ -d.y, d.x });
  return reach;
}

bool DiagramBuilder::MayBeat(std::size_t g, double angleFloor, Point2 low, Point2 high,
  const SegmentTree::Reach& reach, double threshold) const
{
  const Point2 v = this->Edges.Position(g);
  const double perLength = this->Options.lengthWeight / this->Edges.CharacteristicLength;
  if (angleFloor + this->Options.angleWeight * reach.endTermFloor +
      perLength * SegmentTree::DistanceToBox(v, reach.low, reach.high) <= threshold)
  {
    return true;
  }
  // A foot inside a segment adds no angle term at its end, but it lies on the segment and
  // its line runs along the segment's normal (the direction test last: it costs most).
  return angleFloor + perLength * SegmentTree::DistanceToBox(v, low, high) <= threshold &&
    (reach.normals & SegmentTree::DirectionsTowardBox(v, low, high)) != 0;
}

std::pair<Point2, Point2> DiagramBuilder::SectorBox(std::size_t g, double radius) const
{
  const Point2 v = this->Edges.Position(g);
  const auto& [unitLow, unitHigh] = this->UnitSectors[this->ReflexSlot[g]];
  // Widen by a rounding margin so that lines along an axis are not cut off.
  const double margin = 1e-9 * (radius + Length(v));
  return { { v.x + radius * unitLow.x - margin, v.y + radius * unitLow.y - margin },
    { v.x + radius * unitHigh.x + margin, v.y + radius * unitHigh.y + margin } };
}

double DiagramBuilder::MinimumAngleTerm(std::size_t g) const
{
  const auto edges = this->Edges.EdgesAt(g);
  const double phi = CounterClockwiseAngle(edges.second, edges.first);
  const double low = std::max(0.0, phi - this->MaxResolvedAngle);
  const double high = std::min(phi, this->MaxResolvedAngle);
  const double base = Degrees(Atan2(edges.second.y, edges.second.x));
  // |cos| sums are concave between their zeros: the minimum is at the ends of the range or
  // where one term vanishes.
  std::array<double, 8> angles{ low, high };
  std::size_t count = 2;
  for (const Point2& edge : { edges.first, edges.second })
  {
    const double toEdge = CounterClockwiseAngle(edges.second, edge);
    for (double offset : { 90.0, 270.0, -90.0 })
    {
      const double a = toEdge + offset;
      if (a > low && a < high)
      {
        angles[count++] = a;
      }
    }
  }
  double minimum = HUGE_VAL;
  for (std::size_t i = 0; i < count; ++i)
  {
    const double a = angles[i];
    const double r = (base + a) * Pi / 180.0;
    const Point2 u = CosSin(r);
    minimum = std::min(minimum, AbsCos(u, edges.first) + AbsCos(u, edges.second));
  }
  return low < high ? minimum : HUGE_VAL;
}

bool DiagramBuilder::Visible(std::size_t from, const FarEnd& end) const
{
  const Point2 start = this->Edges.Position(from);
  const Point2 stop = this->Edges.PositionAt(end.segment, end.t);
  if (!this->EntersFace(from, stop - start))
  {
    return false;
  }
  if (end.IsNode() && !this->EntersFace(end.segment, start - stop))
  {
    return false;
  }
  const std::size_t before = this->Edges.Previous(from);
  const std::size_t endBefore = end.IsNode() ? this->Edges.Previous(end.segment) : end.segment;
  // Through the tree, not the grid: a staircase's lines run half across the face past a
  // boundary whose grid cells hold hundreds of segments each (cells are sized by the
  // face's area, the boundary lies along its diagonal). The segments the line meets and
  // the nodes it passes in one walk down the tree.
  const Segment2 line{ start, stop };
  const double margin = 1e-9 * this->Edges.CharacteristicLength;
  const Point2 d = stop - start;
  return !this->Tree.AnyNearSegmentOrInBox(start, stop,
    [&](std::size_t s) {
      return s != from && s != before && s != end.segment && s != endBefore &&
        SegmentsMeet(line, this->Edges.Segment(s));
    },
    { std::min(start.x, stop.x) - margin, std::min(start.y, stop.y) - margin },
    { std::max(start.x, stop.x) + margin, std::max(start.y, stop.y) + margin }, [&](std::size_t s) {
      if (s == from || (end.IsNode() && s == end.segment))
      {
        return false;
      }
      const Point2 node = this->Edges.Position(s);
      // A foot within the margin of an end of its own segment ends there: on a face 10^6
      // long a node 0.00035 from a foot, 1e-9 l_c being 0.0004, refused the projection.
      if (!end.IsNode() && (s == end.segment || s == this->Edges.Next(end.segment)) &&
        Length(node - stop) <= margin)
      {
        return false;
      }
      const double t = std::clamp(Dot(node - start, d) / Dot(d, d), 0.0, 1.0);
      return Length(node - (start + t * d)) <= margin;
    },
    from); // segment `from` starts at the line's start
}

std::optional<FarEnd> DiagramBuilder::OrthogonalFoot(std::size_t g, std::size_t s) const
{
  if (s == g || s == this->Edges.Previous(g))
  {
    return std::nullopt;
  }
  const Point2 v = this->Edges.Position(g);
  const Point2 p = this->Edges.Position(s);
  const Point2 d = this->Edges.Position(this->Edges.Next(s)) - p;
  const double t = Dot(v - p, d) / Dot(d, d);
  // A foot on a node may fall just outside both of its segments by rounding.
  if (t < -1e-9 || t > 1.0 + 1e-9)
  {
    return std::nullopt;
  }
  return FarEnd{ s, t < 1e-9 ? 0.0 : (t > 1.0 - 1e-9 ? 1.0 : t) };
}

bool DiagramBuilder::FootOnVertex(const FarEnd& foot) const
{
  return (foot.t == 0.0 && IsVertexKind(this->Edges.Node(foot.segment).kind)) ||
    (foot.t == 1.0 && IsVertexKind(this->Edges.Node(this->Edges.Next(foot.segment)).kind));
}

void DiagramBuilder::Candidates(
  std::size_t g, double radius, double minEndDistance, std::vector<FarEnd>& out) const
{
  const Point2 v = this->Edges.Position(g);
  out.clear();
  auto consider = [&](FarEnd end) {
    if (end.t >= 1.0)
    {
      end = { this->Edges.Next(end.segment), 0.0 };
    }
    if (!(end.IsNode() && end.segment == g) &&
      WithinReach(Length(this->Edges.PositionAt(end.segment, end.t) - v), radius))
    {
      out.push_back(end);
    }
  };

  const auto sector = this->SectorBox(g, radius);
  this->Edges.Segments().VisitBox(sector.first, sector.second, [&](std::size_t s) {
      const std::optional<FarEnd> foot = this->OrthogonalFoot(g, s);
      if (!foot)
      {
        return;
      }
      if (this->FootOnVertex(*foot))
      {
        consider(*foot);
        return;
      }
      if (!this->PairVertexAllowed(s, foot->t, minEndDistance))
      {
        // The edge is constrained here: the next best choice may be its end vertices. Only
        // where the foot is in reach (within the radius, resolving g): segments are found by
        // their boxes, and which boxes meet the sector's box turns with the face.
        const Point2 footPosition = this->Edges.PositionAt(s, foot->t);
        if (this->Edges.EdgeHasEndsAt(s) && WithinReach(Length(footPosition - v), radius) &&
          this->Resolves(g, footPosition - v))
        {
          consider({ this->Edges.EdgeFirstNode(s), 0.0 });
          consider({ this->Edges.EdgeLastNode(s), 0.0 });
        }
        return;
      }
      consider(*foot);
    });
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

void DiagramBuilder::CandidatesOfSegment(std::size_t g, std::size_t s, std::vector<Found>& out) const
{
  const Point2 v = this->Edges.Position(g);
  const Segment2& segment = this->Edges.Segment(s);
  const Segment2 box = BoxOf(segment);
  // As Candidates does, but the radius left for later: each end with the distance it
  // must be within.
  auto consider = [&](FarEnd end, double beyond) {
    if (end.t >= 1.0)
    {
      end = { this->Edges.Next(end.segment), 0.0 };
    }
    if (!(end.IsNode() && end.segment == g))
    {
      out.push_back({ end, std::max(beyond, Length(this->Edges.PositionAt(end.segment, end.t) - v)), box });
    }
  };
  if (IsReflexKind(this->Edges.Node(s).kind) && s != g)
  {
    const Point2 p = this->Edges.Position(s);
    out.push_back({ { s, 0.0 }, Length(p - v), { p, p } });
  }
  const std::optional<FarEnd> foot = this->OrthogonalFoot(g, s);
  if (!foot)
  {
    return;
  }
  if (this->FootOnVertex(*foot) || this->PairVertexAllowed(s, foot->t, this->MinEndDistance))
  {
    consider(*foot, 0.0);
    return;
  }
  const Point2 footPosition = this->Edges.PositionAt(s, foot->t);
  if (this->Edges.EdgeHasEndsAt(s) && this->Resolves(g, footPosition - v))
  {
    const double footDistance = Length(footPosition - v);
    consider({ this->Edges.EdgeFirstNode(s), 0.0 }, footDistance);
    consider({ this->Edges.EdgeLastNode(s), 0.0 }, footDistance);
  }
}

std::optional<Ranked> DiagramBuilder::NearestCandidate(std::size_t g, double angleFloor,
  SegmentTree::Cursor& cursor, std::vector<Found>& found,
  std::vector<Ranked>& ordered) const
{
  const Point2 v = this->Edges.Position(g);
  const double lc = this->Edges.CharacteristicLength;
  const double lengthWeight = std::max(this->Options.lengthWeight, 1e-12);
  cursor.Reset(v, g); // segment g starts at v
  found.clear();
  std::optional<Ranked> best;
  const ResolvingSector resolving = this->SectorOf(g);
  // Subtrees whose W bound is clearly above the best's (by more than the 1e-9 at which W
  // are compared) cannot give the winner: skipped once a best is found.
  const auto keep = [&](Point2 low, Point2 high, const SegmentTree::Reach* reach) {
    return resolving.MayResolve(low, high) &&
      (!reach || !best ||
        this->MayBeat(g, angleFloor, low, high, *reach, best->factor + 1e-8 * (1.0 + std::fabs(best->factor))));
  };
  // Beyond this distance no candidate can beat the best (W is at least the angle floor
  // plus the length term; with a margin over the 1e-9 at which W are compared).
  double beatable = HUGE_VAL;
  for (double radius = this->Options.elementSize; radius < 4.0 * lc + this->Options.elementSize;
       radius *= 2.0)
  {
    // Segments nearer than the radius (with a margin over WithinReach's) give the
    // candidates within it; farther ones wait in the cursor.
    const double reach = (1.0 + 1e-8) * radius + 1e-12 * (std::fabs(v.x) + std::fabs(v.y));
    const auto sector = this->SectorBox(g, radius);
    // Candidates in reach and in the sector's box at this radius, the best first.
    auto evaluate = [&] {
      ordered.clear();
      for (std::size_t i = 0; i < found.size();)
      {
        if (WithinReach(found[i].distance, radius) && BoxesMeet(found[i].box, sector.first, sector.second))
        {
          const FarEnd end = found[i].end;
          const Point2 stop = this->Edges.PositionAt(end.segment, end.t);
          if (this->Resolves(g, stop - v))
          {
            ordered.emplace_back(end, this->Factor(g, end));
          }
          found[i] = found.back();
          found.pop_back();
          continue;
        }
        ++i;
      }
      std::sort(ordered.begin(), ordered.end());
      for (const Ranked& entry : ordered)
      {
        if (best && !(entry < *best))
        {
          break;
        }
        if (this->Visible(g, entry.end))
        {
          best = entry;
          cursor.Narrow();
          beatable = (1.0 + 1e-9) * (entry.factor + 1e-8 * (1.0 + std::fabs(entry.factor)) - angleFloor) * lc /
            lengthWeight;
          break;
        }
      }
    };
    for (std::size_t s; (s = cursor.Next(std::min(reach, beatable), keep)) != SegmentTree::NoSegment;)
    {
      const std::size_t before = found.size();
      this->CandidatesOfSegment(g, s, found);
      if (found.size() > before)
      {
        evaluate(); // a new best narrows what is left to search
      }
    }
    evaluate();
    if (!best)
    {
      continue;
    }
    const double bestLength = Length(this->Edges.PositionAt(best->end.segment, best->end.t) - v);
    const double winnable = (best->factor - angleFloor) * lc / lengthWeight;
    if (radius >= std::min(winnable, 4.0 * bestLength) || radius >= 2.0 * lc)
    {
      break;
    }
  }
  return best;
}

std::optional<double> DiagramBuilder::Evaluate(
  std::size_t g, const FarEnd& end, double below) const
{
  const Point2 v = this->Edges.Position(g);
  const Point2 stop = this->Edges.PositionAt(end.segment, end.t);
  if (!this->Resolves(g, stop - v))
  {
    return std::nullopt;
  }
  // W first: the visibility test is the costly part.
  const double factor = this->Factor(g, end);
  if (!(factor < below) || !this->Visible(g, end))
  {
    return std::nullopt;
  }
  return factor;
}

std::optional<DiagramBuilder::Extension> DiagramBuilder::Extend(std::size_t g, Point2 direction) const
{
  if (!this->EntersFace(g, direction))
  {
    return std::nullopt;
  }
  const Point2 v = this->Edges.Position(g);
  const double reach = 4.0 * this->Edges.CharacteristicLength;
  Extension nearest{ { 0, 0.0 }, HUGE_VAL };
  // March out in doubling lengths, so that a short extension costs little. An extension
  // along an axis is its own bounding box, and the grid's cells in it are the quickest to
  // walk; a slanted one's box holds a part of the boundary that grows with its square (a
  // star's extensions run across its core: stage 2 of the dent diagram grew fivefold from
  // 2,000 to 4,000 vertices), and it walks down the segment tree's boxes that may hold a
  // point of it instead. Which segment is nearest does not depend on the order of the
  // visits, so both find the same.
  const bool alongAnAxis = std::min(std::fabs(direction.x), std::fabs(direction.y)) < 1e-6;
  const double margin = 2e-9 * this->Edges.CharacteristicLength; // beyond the snap below
  for (double length = this->Options.elementSize; nearest.length == HUGE_VAL && length < 2.0 * reach;
       length *= 2.0)
  {
    auto consider = [&](std::size_t s) {
      if (s == g || s == this->Edges.Previous(g))
      {
        return;
      }
      const Point2 p = this->Edges.Position(s);
      const Point2 d = this->Edges.Position(this->Edges.Next(s)) - p;
      // Segments along the extension are no hit; nearly along it (within rounding of the
      // face's placement), their crossing would be noise.
      const double denominator = Cross(direction, d);
      if (std::fabs(denominator) < 1e-9 * Length(d))
      {
        return;
      }
      const double along = Cross(p - v, d) / denominator;
      double t = Cross(p - v, direction) / denominator;
      // Within rounding of the face's placement (1e-9 l_c: a small face far from the
      // origin has its points moved by 1e-8 of a segment) the segment's ends are hit.
      const double snap = 1e-9 * this->Edges.CharacteristicLength / Length(d);
      if (along <= 0.0 || along > length || t < -snap || t > 1.0 + snap || along >= nearest.length)
      {
        return;
      }
      t = std::clamp(t, 0.0, 1.0);
      nearest.length = along;
      nearest.end = t >= 1.0 - snap ? FarEnd{ this->Edges.Next(s), 0.0 }
                                    : FarEnd{ s, t <= snap ? 0.0 : t };
    };
    const Point2 far = v + length * direction;
    const Segment2 box = BoxOf({ v, far });
    const Point2 low = box.a;
    const Point2 high = box.b;
    if (alongAnAxis)
    {
      this->Edges.Segments().VisitBox(low, high, consider);
      continue;
    }
    const Point2 widenedLow{ low.x - margin, low.y - margin };
    const Point2 widenedHigh{ high.x + margin, high.y + margin };
    this->Tree.Any(
      [&](Point2 boxLow, Point2 boxHigh) {
        if (boxHigh.x < widenedLow.x || boxLow.x > widenedHigh.x || boxHigh.y < widenedLow.y ||
          boxLow.y > widenedHigh.y)
        {
          return false;
        }
        int below = 0;
        int above = 0;
        for (const Point2 corner : { boxLow, boxHigh, Point2{ boxLow.x, boxHigh.y }, Point2{ boxHigh.x, boxLow.y } })
        {
          const double side = Cross(direction, corner - v); // direction is a unit vector
          below += side < -margin ? 1 : 0;
          above += side > margin ? 1 : 0;
        }
        return below < 4 && above < 4;
      },
      [&](std::size_t s) {
        consider(s);
        return false; // every segment that may be hit is seen
      });
  }
  if (nearest.length == HUGE_VAL)
  {
    return std::nullopt;
  }
  return nearest;
}

void DiagramBuilder::EndExtensions(NotchDiagram& diagram) const
{
  this->MergeCloseEnds(diagram.splitLines);
  diagram.meetingLines = this->StopAtEarlierLines(diagram.splitLines);
  this->CountParts(diagram);
}

std::vector<std::pair<std::size_t, std::size_t>> DiagramBuilder::StopAtEarlierLines(
  std::vector<SplitLine>& lines) const
{
  std::vector<Segment2> segments;
  std::vector<std::size_t> origins;
  segments.reserve(lines.size());
  origins.reserve(lines.size());
  for (const SplitLine& line : lines)
  {
    segments.push_back({ line.start, line.end });
    origins.push_back(this->Edges.Global(line.from));
  }
  // Crossings within rounding of a line's end (relative to the face) are the line reaching
  // that end: a cut there would leave a sliver of a segment.
  std::vector<std::pair<std::size_t, std::size_t>> meeting;
  const std::vector<LineStop> stops =
    ags::StopAtEarlierLines(segments, origins, 1e-9 * this->Edges.CharacteristicLength, &meeting);
  for (std::size_t i = 0; i < lines.size(); ++i)
  {
    if (stops[i].line == LineStop::NoLine)
    {
      continue;
    }
    SplitLine& line = lines[i];
    const SplitLine& hit = lines[stops[i].line];
    line.end = line.start + stops[i].fraction * (line.end - line.start);
    line.endsOnLine = stops[i].line;
    line.factor = SplitLineFactor(line.start, line.end, this->Edges.EdgesAt(this->Edges.Global(line.from)),
      { hit.start - line.end, hit.end - line.end }, this->Options.angleWeight, this->Options.lengthWeight,
      this->Edges.CharacteristicLength);
  }
  return meeting;
}

void DiagramBuilder::MergeCloseEnds(std::vector<SplitLine>& lines) const
{
  const double tolerance = 1e-9 * this->Edges.CharacteristicLength;
  std::vector<std::size_t> inside; // lines that end inside a segment, in boundary order
  for (std::size_t i = 0; i < lines.size(); ++i)
  {
    SplitLine& line = lines[i];
    if (!(line.to.t > 0.0))
    {
      continue;
    }
    const std::size_t s = this->Edges.Global(line.to);
    const double length = Length(this->Edges.Position(this->Edges.Next(s)) - this->Edges.Position(s));
    if (line.to.t * length <= tolerance || (1.0 - line.to.t) * length <= tolerance)
    {
      const std::size_t node = line.to.t < 0.5 ? s : this->Edges.Next(s);
      line.to = this->Edges.Place(node, 0.0);
      line.end = this->Edges.Position(node);
      continue;
    }
    inside.push_back(i);
  }
  auto place = [&](std::size_t i) { return std::make_tuple(lines[i].to.loop, lines[i].to.node, lines[i].to.t); };
  std::sort(inside.begin(), inside.end(), [&](std::size_t a, std::size_t b) { return place(a) < place(b); });
  for (std::size_t k = 1; k < inside.size(); ++k)
  {
    const SplitLine& previous = lines[inside[k - 1]];
    SplitLine& line = lines[inside[k]];
    if (line.to.loop == previous.to.loop && line.to.node == previous.to.node &&
      Length(line.end - previous.end) <= tolerance)
    {
      line.to = previous.to;
      line.end = previous.end;
    }
  }
}

void DiagramBuilder::FreeSearch()
{
  this->Tree = SegmentTree(std::vector<Segment2>());
  Release(this->ReflexSlot);
  Release(this->Wedges);
  Release(this->UnitEdges);
  Release(this->UnitSectors);
  Release(this->Rays);
}

void DiagramBuilder::CountParts(NotchDiagram& diagram) const
{
  if (this->Options.countParts)
  {
    diagram.partCount = PartsOf(diagram, this->Edges.LoopCount(), this->Options.threads);
  }
}

std::size_t PartsOf(const NotchDiagram& diagram, std::size_t loops, unsigned threads)
{
  // Each line adds a part, each crossing of two lines another, and each line that joins
  // two boundary components (a hole to the rest) adds none.
  const std::size_t lines = diagram.splitLines.size();
  std::vector<std::size_t> parent(loops + lines + diagram.bridges.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](std::size_t x) {
    while (parent[x] != x)
    {
      x = parent[x] = parent[parent[x]];
    }
    return x;
  };
  auto join = [&](std::size_t a, std::size_t b) { parent[find(a)] = find(b); };
  std::vector<Segment2> segments;
  segments.reserve(lines);
  for (std::size_t i = 0; i < lines; ++i)
  {
    const SplitLine& line = diagram.splitLines[i];
    join(loops + i, line.from.loop);
    join(loops + i, line.endsOnLine == SplitLine::NoLine ? line.to.loop : loops + line.endsOnLine);
    segments.push_back({ line.start, line.end });
  }
  for (std::size_t i = 0; i < diagram.bridges.size(); ++i)
  {
    join(loops + lines + i, diagram.bridges[i].from.loop);
    join(loops + lines + i, diagram.bridges[i].to.loop);
  }
  std::size_t crossings = 0;
  // The dent and minimum-rectangle diagrams found the pairs of their stopped lines that may
  // meet on the way; the notch diagram's are found here.
  const auto found =
    diagram.meetingLines ? std::vector<std::pair<std::size_t, std::size_t>>() : MeetingPairs(segments, threads);
  for (const auto& [i, j] : diagram.meetingLines ? *diagram.meetingLines : found)
  {
    const auto& split = diagram.splitLines;
    if (split[i].endsOnLine == j || split[j].endsOnLine == i)
    {
      continue; // a line ending on another is no crossing
    }
    // Proper crossings only: lines sharing an end vertex do not add a part.
    if (SegmentsCross(segments[i], segments[j]))
    {
      ++crossings;
      join(loops + i, loops + j);
    }
  }
  std::set<std::size_t> components;
  for (std::size_t l = 0; l < loops; ++l)
  {
    components.insert(find(l));
  }
  const std::size_t joins = loops - components.size();
  return 1 + lines + diagram.bridges.size() + crossings - joins;
}

} // namespace diagram

std::size_t CountDiagramParts(const NotchDiagram& diagram)
{
  return diagram::PartsOf(diagram, diagram.face.loops.size(), 1);
}

} // namespace ags
