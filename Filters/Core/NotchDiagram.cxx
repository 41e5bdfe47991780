// SPDX-License-Identifier: GPL-3.0-or-later
#include "NotchDiagram.h"

#include "ChordSelection.h"
#include "FaceBoundary.h"
#include "Faces.h"
#include "InputError.h"
#include "LoopBridging.h"
#include "SegmentGrid.h"
#include "SegmentTree.h"
#include "Threads.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <tuple>

namespace ags
{
namespace
{

Point2 Unit(Point2 v)
{
  const double length = Length(v);
  return length > 0.0 ? (1.0 / length) * v : v;
}

/// W values compared at 1e-9: nearly equal lines are told apart by their place on the
/// boundary, not by rounding, so that the choice does not depend on the face's placement.
long long Quantized(double factor)
{
  return std::llround(factor * 1e9);
}

/// |cos| of the angle between two directions.
double AbsCos(Point2 u, Point2 v)
{
  return std::fabs(Dot(Unit(u), Unit(v)));
}

/// Eqn (5) from the line's vector and the unit directions of the edges at its two ends.
double FactorOfUnitEdges(Point2 line, const std::array<Point2, 4>& unitEdges, double angleWeight,
  double lengthWeight, double characteristicLength)
{
  const Point2 unit = Unit(line);
  const double angles = std::fabs(Dot(unit, unitEdges[0])) + std::fabs(Dot(unit, unitEdges[1])) +
    std::fabs(Dot(unit, unitEdges[2])) + std::fabs(Dot(unit, unitEdges[3]));
  return angleWeight * angles + lengthWeight * Length(line) / characteristicLength;
}

/// Whether `distance` is within `radius`, with a rounding margin: on a grid of whole numbers
/// candidates often lie at exactly the radius, and the side rounding puts them on must not
/// depend on the face's placement.
bool WithinReach(double distance, double radius)
{
  return distance <= (1.0 + 1e-9) * radius;
}

// Items per thread at least: the search from a reflex vertex takes a few µs, its pair search
// and a node's set-up far less.
constexpr std::size_t SearchesPerThread = 256;
constexpr std::size_t PairSearchesPerThread = 1024;
constexpr std::size_t NodesPerThread = 4096;
// Reflex vertices between progress reports (and abort checks): a few ms of search.
constexpr std::size_t ReflexPerReport = 512;

/// A far end under evaluation: a node (t == 0) or a point inside segment `segment`.
struct FarEnd
{
  std::size_t segment;
  double t;
  bool IsNode() const { return t == 0.0; }
  bool operator<(const FarEnd& o) const { return std::tie(segment, t) < std::tie(o.segment, o.t); }
  bool operator==(const FarEnd& o) const { return segment == o.segment && t == o.t; }
};

/// A candidate far end with its W, ordered by W at 1e-9 and then by place on the boundary
/// (the quantized W kept, not recomputed per comparison).
struct Ranked
{
  Ranked(FarEnd end_, double factor_)
    : key(Quantized(factor_))
    , end(end_)
    , factor(factor_)
  {
  }
  long long key;
  FarEnd end;
  double factor;
  bool operator<(const Ranked& o) const
  {
    return std::tie(key, end.segment, end.t) < std::tie(o.key, o.end.segment, o.end.t);
  }
};

/// The segments a grid holds.
std::vector<Segment2> SegmentsOf(const SegmentGrid& grid)
{
  std::vector<Segment2> segments;
  segments.reserve(grid.size());
  for (std::size_t i = 0; i < grid.size(); ++i)
  {
    segments.push_back(grid[i]);
  }
  return segments;
}

/// Whether two boxes, each from its low corner a to its high corner b, meet.
bool BoxesMeet(const Segment2& box, Point2 low, Point2 high)
{
  return box.b.x >= low.x && box.a.x <= high.x && box.b.y >= low.y && box.a.y <= high.y;
}

class DiagramBuilder
{
public:
  DiagramBuilder(const MarkedFace& face, const NotchDiagramOptions& options,
    const std::vector<bool>& frozenLoops, const std::vector<FrozenEdge>& frozenEdges,
    const ProgressCallback& progress)
    : Options(options)
    , Progress(progress)
    , Edges(face, frozenLoops, frozenEdges)
    , MaxResolvedAngle(180.0 + options.splitAngleTolerance)
    , MinEndDistance(options.minEdgeEndDistance < 0 ? options.elementSize : options.minEdgeEndDistance)
    , Tree(SegmentsOf(this->Edges.Segments()))
  {
    ReportProgress(progress, 0.07);
    const std::size_t nodes = this->Edges.NodeCount();
    for (std::size_t g = 0; g < nodes; ++g)
    {
      if (IsReflexKind(this->Edges.Node(g).kind))
      {
        this->Reflex.push_back(g);
      }
    }
    this->UnitSectors.resize(nodes);
    this->Rays.resize(nodes);
    this->UnitEdges.resize(nodes);
    this->Wedges.resize(nodes);
    // Each node on its own, on the threads the search will use (trigonometry per node).
    ForEachChunk(nodes, ThreadCount(options.threads, nodes, NodesPerThread),
      [this](std::size_t, std::size_t first, std::size_t last) {
        for (std::size_t g = first; g < last; ++g)
        {
          if (IsReflexKind(this->Edges.Node(g).kind))
          {
            this->UnitSectors[g] = this->UnitSector(g);
            this->Rays[g] = this->RaysOfSector(g);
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
      });
  }

  NotchDiagram Notch();
  NotchDiagram Dent();
  NotchDiagram Rectangles();

private:
  /// Whether a line leaving node g in direction u starts into the face, strictly between
  /// the node's two edges.
  bool EntersFace(std::size_t g, Point2 u) const
  {
    const double turn = PseudoAngle(this->Edges.EdgesAt(g).second, u);
    return turn > 0.0 && turn < this->Wedges[g].face;
  }
  /// Whether it also leaves no angle above MaxResolvedAngle on either side.
  bool Resolves(std::size_t g, Point2 u) const
  {
    const double turn = PseudoAngle(this->Edges.EdgesAt(g).second, u);
    const Wedge& wedge = this->Wedges[g];
    return turn > 0.0 && turn < wedge.face && turn >= wedge.resolvedLow && turn <= wedge.resolvedHigh;
  }
  /// The bounding box of the unit directions that resolve node g.
  std::pair<Point2, Point2> UnitSector(std::size_t g) const;
  struct SectorRays;
  SectorRays RaysOfSector(std::size_t g) const;
  /// The bounding box of the directions that resolve reflex node g, out to `radius`:
  /// candidates lie in that sector, a quarter of the square around an orthogonal notch.
  std::pair<Point2, Point2> SectorBox(std::size_t g, double radius) const;
  /// The smallest angle part of eqn (5) at node g over the directions that resolve it:
  /// a lower bound that stops the nearest-candidate search early.
  double MinimumAngleTerm(std::size_t g) const;
  /// SplitLineFactor with the unit edge directions kept per node; inside a segment both
  /// edges run along it.
  double Factor(std::size_t from, const FarEnd& end) const
  {
    const auto& start = this->UnitEdges[from];
    const auto& stop = this->UnitEdges[end.segment];
    const std::array<Point2, 4> unitEdges{ start.first, start.second,
      end.IsNode() ? stop.first : -1.0 * stop.second, stop.second };
    return FactorOfUnitEdges(this->Edges.PositionAt(end.segment, end.t) - this->Edges.Position(from),
      unitEdges, this->Options.angleWeight, this->Options.lengthWeight,
      this->Edges.CharacteristicLength);
  }
  /// Whether the line from node `from` to `end` stays inside the face: it enters the face
  /// at both ends, touches no boundary segment but those at its ends, and passes no boundary
  /// node within 1e-9 l_c (a line through a node, tilted by the rounding of a node's place
  /// on an edge, misses it and may run along the edge after it). `scratch`, for the
  /// boundary's grid, belongs to the calling thread.
  bool Visible(std::size_t from, const FarEnd& end, SegmentGrid::Scratch& scratch) const;
  SplitLine MakeLine(std::size_t from, const FarEnd& end, double factor, bool both) const
  {
    SplitLine line;
    line.from = this->Edges.Place(from, 0.0);
    line.to = this->Edges.Place(end.segment, end.t);
    line.start = this->Edges.Position(from);
    line.end = this->Edges.PositionAt(end.segment, end.t);
    line.factor = factor;
    line.resolvesBoth = both;
    return line;
  }
  /// Far ends of the candidate lines of reflex vertex g within distance `radius`, sorted;
  /// pair vertices keep `minEndDistance` from edge ends.
  void Candidates(std::size_t g, double radius, double minEndDistance, std::vector<FarEnd>& out) const;
  /// A far end found from a segment, with the distance within which it is a candidate and
  /// the box that must meet the sector's (see Candidates): the search meets it once and
  /// keeps it until its radius reaches it.
  struct Found
  {
    FarEnd end;
    double distance;
    Segment2 box;
  };
  /// The far ends Candidates takes from segment s for reflex node g, at any radius, and
  /// node s itself when it is another reflex vertex.
  void CandidatesOfSegment(std::size_t g, std::size_t s, std::vector<Found>& out) const;
  /// The search from reflex node g of Notch() without kept candidates: the best visible
  /// candidate, in the order of Ranked, among those within the first radius (the element
  /// size doubled) at which no farther candidate could win, as a search of whole boxes
  /// finds it, but met nearest first and in the resolving sector only, and stopped where no
  /// farther candidate could beat the best (the cost grows with what lies in reach, not with
  /// the square of the reach).
  std::optional<Ranked> NearestCandidate(std::size_t g, double angleFloor, SegmentTree::Cursor& cursor,
    SegmentGrid::Scratch& scratch, std::vector<Found>& found, std::vector<Ranked>& ordered) const;
  /// Whether a box may hold points in the directions that resolve reflex node g (a
  /// conservative test: the two half-planes of a sector up to a half-turn, with a margin).
  bool MayResolve(std::size_t g, Point2 low, Point2 high) const;
  /// The W of the line from g to `end` when that line is admissible and its W is below
  /// `below` (with keepCandidates, every admissible line counts).
  std::optional<double> Evaluate(
    std::size_t g, const FarEnd& end, double below, SegmentGrid::Scratch& scratch) const;
  /// A pair vertex inside an edge keeps `minEndDistance` from the edge's ends, off frozen
  /// edges.
  bool PairVertexAllowed(std::size_t segment, double t, double minEndDistance) const
  {
    if (this->Edges.EdgeFrozenAt(segment))
    {
      return false;
    }
    if (!this->Edges.EdgeHasEndsAt(segment))
    {
      return true;
    }
    // With a rounding slack, so that a foot exactly at the distance is allowed wherever
    // the face lies.
    const double along = this->Edges.AlongEdge(segment, t);
    const double least = minEndDistance - 1e-9 * this->Options.elementSize;
    return along >= least && this->Edges.EdgeLengthOf(segment) - along >= least;
  }
  void CountParts(NotchDiagram& diagram) const;
  /// Where the extension of an edge from node g in `direction` (a unit vector) first meets
  /// the boundary, within four characteristic lengths; none when it does not enter the face.
  struct Extension
  {
    FarEnd end;
    double length;
  };
  std::optional<Extension> Extend(std::size_t g, Point2 direction) const;
  /// The unit directions in which the edges at reflex vertex g extend into the face. A
  /// virtual reflex vertex (on a bend, or splitting a smooth hole) has no edges of its own
  /// to extend: its one extension runs along the boundary's normal into the face.
  std::vector<Point2> EdgeExtensions(std::size_t g) const
  {
    const auto edges = this->Edges.EdgesAt(g);
    if (this->Edges.Node(g).kind != VertexKind::VirtualReflex)
    {
      return { Unit(-1.0 * edges.first), Unit(-1.0 * edges.second) };
    }
    const Point2 forward = Unit(edges.second - edges.first);
    return { { -forward.y, forward.x } };
  }
  /// Throws InputError unless every boundary segment runs along the unit vector `axis` or
  /// across it.
  void CheckRectilinear(Point2 axis) const;
  static constexpr std::size_t NoChord = std::numeric_limits<std::size_t>::max();
  /// Cuts each dent line at the first earlier line it crosses (paper 4.2: extensions stop
  /// where they meet the boundary or each other).
  void StopAtEarlierLines(std::vector<SplitLine>& lines);
  /// Gives the boundary ends of lines that lie within rounding of each other one place,
  /// and moves an end within rounding of a node onto the node: two lines that reach one
  /// boundary point along different paths (a dent line and a hole edge's extension) arrive
  /// a few 1e-16 apart, and two pair vertices there would leave a segment of 1e-14 that
  /// stage 3 refuses (or a sliver virtual face).
  void MergeCloseEnds(std::vector<SplitLine>& lines) const;

  struct Wedge
  {
    double face;         ///< the interior angle
    double resolvedLow;  ///< the turns that resolve the node
    double resolvedHigh;
  };

  const NotchDiagramOptions& Options;
  const ProgressCallback& Progress;
  FaceBoundary Edges;
  double MaxResolvedAngle;
  const double MinEndDistance;
  /// The boundary segments again, for the nearest-first search (the grid serves the box
  /// and visibility queries).
  SegmentTree Tree;
  std::vector<std::size_t> Reflex;
  std::vector<Wedge> Wedges; ///< per node
  std::vector<std::pair<Point2, Point2>> UnitEdges; ///< per node: EdgesAt, as unit vectors
  /// Per node, UnitSector for reflex nodes (empty boxes elsewhere): computed once, not per
  /// query, and shared by the threads of the search.
  std::vector<std::pair<Point2, Point2>> UnitSectors;
  /// Per reflex node, the rays that bound its resolving directions, counter-clockwise, and
  /// whether they are at most a half-turn apart (MayResolve prunes only then).
  struct SectorRays
  {
    Point2 first;
    Point2 last;
    bool convex = false;
  };
  std::vector<SectorRays> Rays;
};

std::pair<Point2, Point2> DiagramBuilder::UnitSector(std::size_t g) const
{
  const double phi = this->Edges.AngleAt(g);
  const double low = std::max(0.0, phi - this->MaxResolvedAngle);
  const double high = std::min(phi, this->MaxResolvedAngle);
  const Point2 next = this->Edges.EdgesAt(g).second;
  const double base = Degrees(std::atan2(next.y, next.x));
  Point2 boxLow{ 0.0, 0.0 };
  Point2 boxHigh{ 0.0, 0.0 };
  auto include = [&](double degrees) {
    const double r = degrees * Pi / 180.0;
    const Point2 p{ std::cos(r), std::sin(r) };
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
  const double base = std::atan2(next.y, next.x);
  const double first = base + low * Pi / 180.0;
  const double last = base + high * Pi / 180.0;
  return { { std::cos(first), std::sin(first) }, { std::cos(last), std::sin(last) }, high - low <= 180.0 };
}

bool DiagramBuilder::MayResolve(std::size_t g, Point2 low, Point2 high) const
{
  const SectorRays& rays = this->Rays[g];
  if (!rays.convex)
  {
    return true;
  }
  const Point2 v = this->Edges.Position(g);
  // Outside when every corner is beyond one bounding ray's line, by more than a margin
  // (a millionth of a radian, and rounding) that keeps every direction Resolves accepts.
  bool insideFirst = false;
  bool insideLast = false;
  for (const Point2 corner : { low, high, Point2{ low.x, high.y }, Point2{ high.x, low.y } })
  {
    const Point2 d = corner - v;
    const double margin = 1e-6 * (std::fabs(d.x) + std::fabs(d.y)) + 1e-12 * (std::fabs(v.x) + std::fabs(v.y));
    insideFirst = insideFirst || Cross(rays.first, d) >= -margin;
    insideLast = insideLast || Cross(d, rays.last) >= -margin;
  }
  return insideFirst && insideLast;
}

std::pair<Point2, Point2> DiagramBuilder::SectorBox(std::size_t g, double radius) const
{
  const Point2 v = this->Edges.Position(g);
  const auto& [unitLow, unitHigh] = this->UnitSectors[g];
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
  const double base = Degrees(std::atan2(edges.second.y, edges.second.x));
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
    const Point2 u{ std::cos(r), std::sin(r) };
    minimum = std::min(minimum, AbsCos(u, edges.first) + AbsCos(u, edges.second));
  }
  return low < high ? minimum : HUGE_VAL;
}

bool DiagramBuilder::Visible(std::size_t from, const FarEnd& end, SegmentGrid::Scratch& scratch) const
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
  if (this->Edges.Segments().Touches(start, stop, scratch, [&](std::size_t s) {
        return s == from || s == before || s == end.segment || s == endBefore;
      }))
  {
    return false;
  }
  const double margin = 1e-9 * this->Edges.CharacteristicLength;
  const Point2 d = stop - start;
  bool grazes = false;
  this->Edges.Segments().VisitBox({ std::min(start.x, stop.x) - margin, std::min(start.y, stop.y) - margin },
    { std::max(start.x, stop.x) + margin, std::max(start.y, stop.y) + margin }, [&](std::size_t s) {
      if (s == from || (end.IsNode() && s == end.segment))
      {
        return;
      }
      const Point2 node = this->Edges.Position(s);
      const double t = std::clamp(Dot(node - start, d) / Dot(d, d), 0.0, 1.0);
      grazes = grazes || Length(node - (start + t * d)) <= margin;
    });
  return !grazes;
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
      if (s == g || s == this->Edges.Previous(g))
      {
        return;
      }
      // The orthogonal projection.
      const Point2 p = this->Edges.Position(s);
      const Point2 d = this->Edges.Position(this->Edges.Next(s)) - p;
      double t = Dot(v - p, d) / Dot(d, d);
      // A foot on a node may fall just outside both of its segments by rounding.
      if (t < -1e-9 || t > 1.0 + 1e-9)
      {
        return;
      }
      t = t < 1e-9 ? 0.0 : (t > 1.0 - 1e-9 ? 1.0 : t);
      const FarEnd foot{ s, t };
      const bool footOnVertex = (t == 0.0 && IsVertexKind(this->Edges.Node(s).kind)) ||
        (t == 1.0 && IsVertexKind(this->Edges.Node(this->Edges.Next(s)).kind));
      if (footOnVertex)
      {
        consider(foot);
        return;
      }
      if (!this->PairVertexAllowed(s, t, minEndDistance))
      {
        // The edge is constrained here: the next best choice may be its end vertices. Only
        // where the foot is in reach (within the radius, resolving g): segments are found by
        // their boxes, and which boxes meet the sector's box turns with the face.
        const Point2 footPosition = this->Edges.PositionAt(s, t);
        if (this->Edges.EdgeHasEndsAt(s) && WithinReach(Length(footPosition - v), radius) &&
          this->Resolves(g, footPosition - v))
        {
          consider({ this->Edges.EdgeFirstNode(s), 0.0 });
          consider({ this->Edges.EdgeLastNode(s), 0.0 });
        }
        return;
      }
      consider(foot);
    });
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

void DiagramBuilder::CandidatesOfSegment(std::size_t g, std::size_t s, std::vector<Found>& out) const
{
  const Point2 v = this->Edges.Position(g);
  const Segment2& segment = this->Edges.Segments()[s];
  const Segment2 box{ { std::min(segment.a.x, segment.b.x), std::min(segment.a.y, segment.b.y) },
    { std::max(segment.a.x, segment.b.x), std::max(segment.a.y, segment.b.y) } };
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
  if (s == g || s == this->Edges.Previous(g))
  {
    return;
  }
  const Point2 p = this->Edges.Position(s);
  const Point2 d = this->Edges.Position(this->Edges.Next(s)) - p;
  double t = Dot(v - p, d) / Dot(d, d);
  if (t < -1e-9 || t > 1.0 + 1e-9)
  {
    return;
  }
  t = t < 1e-9 ? 0.0 : (t > 1.0 - 1e-9 ? 1.0 : t);
  const FarEnd foot{ s, t };
  const bool footOnVertex = (t == 0.0 && IsVertexKind(this->Edges.Node(s).kind)) ||
    (t == 1.0 && IsVertexKind(this->Edges.Node(this->Edges.Next(s)).kind));
  if (footOnVertex || this->PairVertexAllowed(s, t, this->MinEndDistance))
  {
    consider(foot, 0.0);
    return;
  }
  const Point2 footPosition = this->Edges.PositionAt(s, t);
  if (this->Edges.EdgeHasEndsAt(s) && this->Resolves(g, footPosition - v))
  {
    const double footDistance = Length(footPosition - v);
    consider({ this->Edges.EdgeFirstNode(s), 0.0 }, footDistance);
    consider({ this->Edges.EdgeLastNode(s), 0.0 }, footDistance);
  }
}

std::optional<Ranked> DiagramBuilder::NearestCandidate(std::size_t g, double angleFloor,
  SegmentTree::Cursor& cursor, SegmentGrid::Scratch& scratch, std::vector<Found>& found,
  std::vector<Ranked>& ordered) const
{
  const Point2 v = this->Edges.Position(g);
  const double lc = this->Edges.CharacteristicLength;
  const double lengthWeight = std::max(this->Options.lengthWeight, 1e-12);
  const auto keep = [&](Point2 low, Point2 high) { return this->MayResolve(g, low, high); };
  cursor.Reset(v);
  found.clear();
  std::optional<Ranked> best;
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
        if (this->Visible(g, entry.end, scratch))
        {
          best = entry;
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
  std::size_t g, const FarEnd& end, double below, SegmentGrid::Scratch& scratch) const
{
  const Point2 v = this->Edges.Position(g);
  const Point2 stop = this->Edges.PositionAt(end.segment, end.t);
  if (!this->Resolves(g, stop - v))
  {
    return std::nullopt;
  }
  // W first: the visibility test is the costly part.
  const double factor = this->Factor(g, end);
  if (!(factor < below) || !this->Visible(g, end, scratch))
  {
    return std::nullopt;
  }
  return factor;
}

NotchDiagram DiagramBuilder::Notch()
{
  NotchDiagram diagram;
  diagram.reflexCount = this->Reflex.size();
  const double lc = this->Edges.CharacteristicLength;
  const double lengthWeight = std::max(this->Options.lengthWeight, 1e-12);

  // Each reflex vertex's best single split line, by eqn (5); ties go to the candidate
  // first in loop order.
  struct Best
  {
    FarEnd end{ 0, 0.0 };
    double factor = HUGE_VAL;
    double length = 0.0;
    SplitLineFallback fallback = SplitLineFallback::None;
  };
  std::vector<Segment2> reflexPoints;
  reflexPoints.reserve(this->Reflex.size());
  for (std::size_t g : this->Reflex)
  {
    reflexPoints.push_back({ this->Edges.Position(g), this->Edges.Position(g) });
  }
  const SegmentGrid reflexGrid(reflexPoints);
  const SegmentTree reflexTree(reflexPoints);
  std::vector<Best> best(this->Reflex.size());
  std::vector<std::vector<Ranked>> allCandidates(this->Reflex.size());
  std::vector<bool> resolved(this->Reflex.size(), false);
  // The search from each reflex vertex only reads the builder and writes its own entries:
  // contiguous ranges of reflex vertices go to threads, each with a scratch of its own for
  // the visibility tests (on its own stack: scratches side by side in memory would share
  // cache lines that every query writes).
  const std::size_t searchThreads =
    ThreadCount(this->Options.threads, this->Reflex.size(), SearchesPerThread);
  ChunkProgress searchProgress(this->Progress, 0.1, 0.7, ReflexPerReport);
  ForEachChunk(this->Reflex.size(), searchThreads, [&](std::size_t chunk, std::size_t first, std::size_t last) {
    SegmentGrid::Scratch scratch(this->Edges.Segments());
    SegmentTree::Cursor cursor(this->Tree);
    std::vector<Ranked> candidates; // buffers reused for every vertex
    std::vector<FarEnd> ends;
    std::vector<Ranked> ordered;
    std::vector<Found> found;
    for (std::size_t r = first; r < last; ++r)
    {
      searchProgress.Step(chunk, r - first, last - first);
      const std::size_t g = this->Reflex[r];
      const double angleFloor = this->Options.angleWeight * this->MinimumAngleTerm(g);
      const Point2 v = this->Edges.Position(g);
      candidates.clear();
      if (!this->Options.keepCandidates)
      {
        if (const auto nearest = this->NearestCandidate(g, angleFloor, cursor, scratch, found, ordered))
        {
          candidates.push_back(*nearest);
        }
      }
      else
      {
        // Every admissible candidate within the final radius is kept: whole boxes, searched
        // again at each radius.
        // Grow the search until no farther candidate could have a smaller W (the angle term's
        // minimum at g plus the length term bounds W from below).
        for (double radius = this->Options.elementSize; radius < 4.0 * lc + this->Options.elementSize;
             radius *= 2.0)
        {
          candidates.clear();
          this->Candidates(g, radius, this->MinEndDistance, ends);
          // Other reflex vertices in reach are candidates too: a line that ends at one may be
          // all that is admissible when the edges around are constrained.
          const auto sector = this->SectorBox(g, radius);
          reflexGrid.VisitBox(sector.first, sector.second, [&](std::size_t q) {
            if (q != r && WithinReach(Length(reflexPoints[q].a - v), radius))
            {
              ends.push_back({ this->Reflex[q], 0.0 });
            }
          });
          std::sort(ends.begin(), ends.end());
          ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
          // W needs no visibility test: rank the resolving candidates by it, then test
          // visibility in that order, stopping at the first visible one.
          ordered.clear();
          for (const FarEnd& end : ends)
          {
            const Point2 stop = this->Edges.PositionAt(end.segment, end.t);
            if (this->Resolves(g, stop - v))
            {
              ordered.emplace_back(end, this->Factor(g, end));
            }
          }
          std::sort(ordered.begin(), ordered.end());
          double bestFactor = HUGE_VAL;
          for (const Ranked& entry : ordered)
          {
            if (this->Visible(g, entry.end, scratch))
            {
              candidates.push_back(entry);
              bestFactor = std::min(bestFactor, entry.factor);
              if (!this->Options.keepCandidates)
              {
                break;
              }
            }
          }
          if (candidates.empty())
          {
            continue;
          }
          // No farther line can beat the best within `reach`; lines more than four times as
          // long as the best one are not sought (they could win only by their angles, and
          // seeking them would make the search cover the face).
          const auto winner = std::min_element(candidates.begin(), candidates.end());
          const double bestLength = Length(this->Edges.PositionAt(winner->end.segment, winner->end.t) - v);
          const double reach = (bestFactor - angleFloor) * lc / lengthWeight;
          if (radius >= std::min(reach, 4.0 * bestLength) || radius >= 2.0 * lc)
          {
            break;
          }
        }
      }
      SplitLineFallback fallback = SplitLineFallback::None;
      if (candidates.empty() && this->MinEndDistance > 0.0)
      {
        // The next best choice, as a last resort: no distance from edge ends.
        fallback = SplitLineFallback::NoEndDistance;
        this->Candidates(g, 4.0 * lc + this->Options.elementSize, 0.0, ends);
        for (const FarEnd& end : ends)
        {
          if (const auto factor = this->Evaluate(g, end, HUGE_VAL, scratch))
          {
            candidates.emplace_back(end, *factor);
          }
        }
      }
      if (candidates.empty())
      {
        // Where no projection, node or vertex falls in a narrow resolving sector (a sharp
        // reflex vertex of a general polygon): the line along the sector's middle to the
        // boundary it meets first, which always resolves the vertex.
        fallback = SplitLineFallback::SectorMiddle;
        const double phi = this->Edges.AngleAt(g);
        const double middle = 0.5 * (std::max(0.0, phi - this->MaxResolvedAngle) +
          std::min(phi, this->MaxResolvedAngle)) * Pi / 180.0;
        const Point2 next = Unit(this->Edges.EdgesAt(g).second);
        const Point2 direction{ std::cos(middle) * next.x - std::sin(middle) * next.y,
          std::sin(middle) * next.x + std::cos(middle) * next.y };
        const auto hit = this->Extend(g, direction);
        if (hit && !(hit->end.t > 0.0 && this->Edges.EdgeFrozenAt(hit->end.segment)))
        {
          if (const auto factor = this->Evaluate(g, hit->end, HUGE_VAL, scratch))
          {
            candidates.emplace_back(hit->end, *factor);
          }
        }
      }
      if (candidates.empty())
      {
        const Point2 p = this->Edges.Position(g);
        std::ostringstream s;
        s << "reflex vertex " << this->Edges.LocalIndex(g) << " of loop "
          << this->Edges.LoopOf(g) << " at (" << p.x << ", " << p.y
          << ") in the face's plane has no admissible split line (every line that would "
             "resolve it leaves the face, crosses the boundary or ends on a constrained edge)";
        throw InputError(s.str());
      }
      // Boundary nodes an element size or two beside a winning projection (paper 5.4: the
      // boundary rediscretized at ElementSize) may make a better line.
      const auto projected = std::min_element(candidates.begin(), candidates.end());
      const FarEnd projection = projected->end;
      const double bound = this->Options.keepCandidates ? HUGE_VAL : projected->factor;
      // Only a line whose W may come below `bound` is evaluated: the angle floor plus the
      // length term bound W from below (with a margin, so that rounding decides nothing).
      auto mayBeat = [&](Point2 stop) {
        return !(angleFloor + this->Options.lengthWeight * Length(stop - v) / lc >=
          bound + 1e-9 * (1.0 + std::fabs(bound)));
      };
      if (projection.t > 0.0 || !IsVertexKind(this->Edges.Node(projection.segment).kind))
      {
        // A reflex vertex within an element size of the projection (Fig. 7a) may take the
        // line instead, so that no sliver remains between the two.
        const Point2 foot = this->Edges.PositionAt(projection.segment, projection.t);
        const double near = this->Options.elementSize;
        reflexGrid.VisitBox({ foot.x - near, foot.y - near }, { foot.x + near, foot.y + near },
          [&](std::size_t q) {
            const FarEnd other{ this->Reflex[q], 0.0 };
            if (q != r && WithinReach(Length(reflexPoints[q].a - foot), near) &&
              mayBeat(reflexPoints[q].a))
            {
              if (const auto factor = this->Evaluate(g, other, bound, scratch))
              {
                candidates.emplace_back(other, *factor);
              }
            }
          });
        const double along = this->Edges.AlongEdge(projection.segment, projection.t);
        for (double offset : { -2.0, -1.0, 1.0, 2.0 })
        {
          const auto located =
            this->Edges.Locate(projection.segment, along + offset * this->Options.elementSize);
          const FarEnd beside{ located.first, located.second };
          if (located.first != FaceBoundary::NoSegment &&
            this->PairVertexAllowed(located.first, located.second, this->MinEndDistance) &&
            mayBeat(this->Edges.PositionAt(located.first, located.second)))
          {
            if (const auto factor = this->Evaluate(g, beside, bound, scratch))
            {
              candidates.emplace_back(beside, *factor);
            }
          }
        }
      }
      const auto winner = std::min_element(candidates.begin(), candidates.end());
      best[r] = { winner->end, winner->factor,
        Length(this->Edges.PositionAt(winner->end.segment, winner->end.t) - this->Edges.Position(g)),
        fallback };
      if (this->Options.keepCandidates)
      {
        allCandidates[r] = candidates;
      }
    }
  });

  // Lines between two reflex vertices that resolve both (eqn 6), where one line is cheaper
  // than the two it replaces; matched greedily by the W they save.
  struct Pair
  {
    std::size_t a;
    std::size_t b;
    double factor;
    double saving;
  };
  // A line replacing two must be shorter than about the two together: search twice a
  // vertex's own line, and let the partner with the longer line find the pair.
  auto pairRadius = [&](std::size_t r) {
    return std::max(2.0 * best[r].length, 0.5 * this->Options.elementSize);
  };
  // The paper's pairs (Fig. 7, eqn 6) are reflex vertices whose two lines would leave a
  // sliver between them: one lies within an element size of the other's own line or of
  // the extension of one of its edges (the orthogonal directions of a rectilinear face).
  // A pair farther off would trade two orthogonal lines for one slanted across the face:
  // on a rectilinear face, no rectangles.
  auto nearOwnLines = [&](std::size_t r, Point2 other) {
    const std::size_t g = this->Reflex[r];
    const Point2 v = this->Edges.Position(g);
    const Point2 offset = other - v;
    const Point2 ownLine = this->Edges.PositionAt(best[r].end.segment, best[r].end.t) - v;
    const double ownLength = Length(ownLine);
    const double near = this->Options.elementSize;
    return (ownLength > 0.0 && std::fabs(Cross(ownLine, offset)) <= near * ownLength) ||
      std::fabs(Cross(this->UnitEdges[g].first, offset)) <= near ||
      std::fabs(Cross(this->UnitEdges[g].second, offset)) <= near;
  };
  // Found per thread, then joined in reflex order: the same list as one thread finds.
  const std::size_t threads =
    ThreadCount(this->Options.threads, this->Reflex.size(), PairSearchesPerThread);
  std::vector<std::vector<Pair>> pairsFound(threads);
  ChunkProgress pairProgress(this->Progress, 0.7, 0.9, ReflexPerReport);
  ForEachChunk(this->Reflex.size(), threads, [&](std::size_t chunk, std::size_t first, std::size_t last) {
    SegmentGrid::Scratch scratch(this->Edges.Segments());
    SegmentTree::Cursor cursor(reflexTree);
    std::vector<Pair> found;
    for (std::size_t r = first; r < last; ++r)
    {
      pairProgress.Step(chunk, r - first, last - first);
      const std::size_t g = this->Reflex[r];
      const Point2 v = this->Edges.Position(g);
      const double radius = pairRadius(r);
      const auto sector = this->SectorBox(g, radius);
      // The reflex vertices in the sector's box, met through the tree in the resolving
      // directions only (the order does not matter: the pairs are sorted below).
      const auto keep = [&](Point2 low, Point2 high) {
        return BoxesMeet({ low, high }, sector.first, sector.second) && this->MayResolve(g, low, high);
      };
      const double reach = (1.0 + 1e-8) * radius + 1e-12 * (std::fabs(v.x) + std::fabs(v.y));
      cursor.Reset(v);
      for (std::size_t q; (q = cursor.Next(reach, keep)) != SegmentTree::NoSegment;)
      {
        // Within the radius, not just within the sector's box: the box reaches farther in
        // some directions than in others, and the pairs found would turn with the face.
        const double distance = Length(reflexPoints[q].a - v);
        if (!WithinReach(distance, radius) || (q <= r && WithinReach(distance, pairRadius(q))))
        {
          continue; // out of reach, or evaluated from q's side
        }
        const std::size_t h = this->Reflex[q];
        const Point2 w = this->Edges.Position(h);
        const FarEnd end{ h, 0.0 };
        if (q == r || !this->Resolves(g, w - v) || !this->Resolves(h, v - w) ||
          !(nearOwnLines(r, w) || nearOwnLines(q, v)))
        {
          continue;
        }
        const double factor = this->Factor(g, end);
        // Where one line only ties with two, two lines it is: the tie must not depend on
        // rounding, so the saving must be clear.
        const double saving = best[r].factor + best[q].factor - factor;
        if (saving > 1e-9 * (best[r].factor + best[q].factor) && this->Visible(g, end, scratch))
        {
          found.push_back({ std::min(r, q), std::max(r, q), factor, saving });
        }
      }
    }
    pairsFound[chunk] = std::move(found);
  });
  std::vector<Pair> pairs;
  for (const std::vector<Pair>& found : pairsFound)
  {
    pairs.insert(pairs.end(), found.begin(), found.end());
  }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& x, const Pair& y) {
    return std::make_tuple(-Quantized(x.saving), x.a, x.b) <
      std::make_tuple(-Quantized(y.saving), y.a, y.b);
  });
  pairs.erase(std::unique(pairs.begin(), pairs.end(),
                [](const Pair& x, const Pair& y) { return x.a == y.a && x.b == y.b; }),
    pairs.end());
  diagram.splitLines.reserve(this->Reflex.size());
  for (const Pair& pair : pairs)
  {
    if (resolved[pair.a] || resolved[pair.b])
    {
      if (this->Options.keepCandidates)
      {
        diagram.candidates.push_back(
          this->MakeLine(this->Reflex[pair.a], { this->Reflex[pair.b], 0.0 }, pair.factor, true));
      }
      continue;
    }
    resolved[pair.a] = resolved[pair.b] = true;
    diagram.splitLines.push_back(
      this->MakeLine(this->Reflex[pair.a], { this->Reflex[pair.b], 0.0 }, pair.factor, true));
  }
  for (std::size_t r = 0; r < this->Reflex.size(); ++r)
  {
    if (!resolved[r])
    {
      diagram.splitLines.push_back(this->MakeLine(this->Reflex[r], best[r].end, best[r].factor, false));
      diagram.splitLines.back().fallback = best[r].fallback;
    }
    if (this->Options.keepCandidates)
    {
      for (const auto& candidate : allCandidates[r])
      {
        if (resolved[r] || !(candidate.end == best[r].end))
        {
          diagram.candidates.push_back(
            this->MakeLine(this->Reflex[r], candidate.end, candidate.factor, false));
        }
      }
    }
  }
  // Multiloop faces (paper 5.5): a split line between two loops joins them; holes that no
  // split line reaches get bridges of their own, which cross no split line.
  this->MergeCloseEnds(diagram.splitLines);
  diagram.bridges = JoinLoops(this->Edges, this->Options, diagram.splitLines);
  this->CountParts(diagram);
  return diagram;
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
  // March out in boxes of doubling length, so that a short extension costs little.
  for (double length = this->Options.elementSize; nearest.length == HUGE_VAL && length < 2.0 * reach;
       length *= 2.0)
  {
    const Point2 far = v + length * direction;
    this->Edges.Segments().VisitBox({ std::min(v.x, far.x), std::min(v.y, far.y) },
      { std::max(v.x, far.x), std::max(v.y, far.y) }, [&](std::size_t s) {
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
        if (along <= 0.0 || along > length || t < -1e-9 || t > 1.0 + 1e-9 || along >= nearest.length)
        {
          return;
        }
        t = std::clamp(t, 0.0, 1.0);
        nearest.length = along;
        nearest.end = t > 1.0 - 1e-9 ? FarEnd{ this->Edges.Next(s), 0.0 }
                                     : FarEnd{ s, t < 1e-9 ? 0.0 : t };
      });
  }
  if (nearest.length == HUGE_VAL)
  {
    return std::nullopt;
  }
  return nearest;
}

NotchDiagram DiagramBuilder::Dent()
{
  NotchDiagram diagram;
  diagram.reflexCount = this->Reflex.size();
  std::set<std::pair<std::tuple<std::size_t, double>, std::tuple<std::size_t, double>>> placed;
  const LoopProgress progress(this->Progress, this->Reflex.size(), 0.1, 0.9, ReflexPerReport);
  for (std::size_t r = 0; r < this->Reflex.size(); ++r)
  {
    progress(r);
    const std::size_t g = this->Reflex[r];
    // Extend both edges at the reflex vertex into the face, to the first boundary point.
    for (const Point2& direction : this->EdgeExtensions(g))
    {
      const auto extension = this->Extend(g, direction);
      if (!extension)
      {
        continue;
      }
      const FarEnd hit = extension->end;
      const auto from = std::make_tuple(g, 0.0);
      const auto to = std::make_tuple(hit.segment, hit.t);
      if (placed.insert(from < to ? std::make_pair(from, to) : std::make_pair(to, from)).second)
      {
        diagram.splitLines.push_back(this->MakeLine(g, hit, this->Factor(g, hit), false));
      }
    }
  }
  this->MergeCloseEnds(diagram.splitLines);
  StopAtEarlierLines(diagram.splitLines);
  this->CountParts(diagram);
  return diagram;
}

void DiagramBuilder::CheckRectilinear(Point2 axis) const
{
  // CAD coordinates of an orthogonal face are exact to rounding: allow a millionth.
  constexpr double tolerance = 1e-6;
  for (std::size_t g = 0; g < this->Edges.NodeCount(); ++g)
  {
    const Point2 along = Unit(this->Edges.Position(this->Edges.Next(g)) - this->Edges.Position(g));
    const double off = std::min(std::fabs(Cross(along, axis)), std::fabs(Dot(along, axis)));
    if (off > tolerance)
    {
      const Point2 p = this->Edges.Position(g);
      std::ostringstream s;
      s << "DiagramType MinimumRectangles needs a rectilinear face, but the boundary of loop "
        << this->Edges.LoopOf(g) << " leaving node " << this->Edges.LocalIndex(g) << " at ("
        << p.x << ", " << p.y << ") in the face's plane runs at "
        << Degrees(std::asin(std::min(off, 1.0)))
        << " degrees to the axes of the outer loop's longest segment";
      throw InputError(s.str());
    }
  }
}

NotchDiagram DiagramBuilder::Rectangles()
{
  // The axes: along and across the outer loop's longest segment, so that a slanted edge
  // is the one named when the face is not rectilinear. Of segments equally long (common on
  // grids), the first: which axis is "along" decides between equal optima below, and that
  // must not depend on rounding.
  Point2 axis{ 1.0, 0.0 };
  double longest = 0.0;
  for (std::size_t g = this->Edges.LoopRange(0).first; g < this->Edges.LoopRange(0).second; ++g)
  {
    const Point2 along = this->Edges.Position(this->Edges.Next(g)) - this->Edges.Position(g);
    if (Length(along) > (1.0 + 1e-9) * longest)
    {
      longest = Length(along);
      axis = Unit(along);
    }
  }
  this->CheckRectilinear(axis);
  NotchDiagram diagram;
  diagram.reflexCount = this->Reflex.size();
  const std::size_t reflexCount = this->Reflex.size();
  std::vector<std::size_t> reflexIndex(this->Edges.NodeCount(), NoChord);
  for (std::size_t r = 0; r < reflexCount; ++r)
  {
    reflexIndex[this->Reflex[r]] = r;
  }

  // A chord: an extension from a reflex vertex that ends at another reflex vertex, where
  // it is an extension too (it resolves both).
  struct Chord
  {
    std::size_t a; ///< reflex indices, a < b
    std::size_t b;
  };
  std::vector<Chord> chords[2]; // horizontal, vertical
  std::vector<std::array<std::optional<Extension>, 2>> extensions(reflexCount);
  std::vector<std::array<std::size_t, 2>> chordAt(reflexCount, { NoChord, NoChord });
  for (std::size_t r = 0; r < reflexCount; ++r)
  {
    const std::size_t g = this->Reflex[r];
    for (const Point2& direction : this->EdgeExtensions(g))
    {
      const int orientation = std::fabs(Dot(direction, axis)) > 0.5 ? 0 : 1;
      auto& extension = extensions[r][orientation];
      extension = this->Extend(g, direction);
      if (!extension || !extension->end.IsNode())
      {
        continue;
      }
      const std::size_t q = reflexIndex[extension->end.segment];
      if (q != NoChord && q > r && this->Resolves(extension->end.segment, -1.0 * direction))
      {
        chordAt[r][orientation] = chordAt[q][orientation] = chords[orientation].size();
        chords[orientation].push_back({ r, q });
      }
    }
  }

  // Chords meet where they share a reflex vertex or cross.
  std::vector<std::pair<std::size_t, std::size_t>> meetings;
  for (std::size_t r = 0; r < reflexCount; ++r)
  {
    if (chordAt[r][0] != NoChord && chordAt[r][1] != NoChord)
    {
      meetings.emplace_back(chordAt[r][0], chordAt[r][1]);
    }
  }
  auto segment = [&](const Chord& chord) {
    return Segment2{ this->Edges.Position(this->Reflex[chord.a]),
      this->Edges.Position(this->Reflex[chord.b]) };
  };
  std::vector<Segment2> horizontal;
  for (const Chord& chord : chords[0])
  {
    horizontal.push_back(segment(chord));
  }
  const SegmentGrid horizontalGrid(horizontal);
  for (std::size_t v = 0; v < chords[1].size(); ++v)
  {
    const Segment2 s = segment(chords[1][v]);
    horizontalGrid.VisitBox({ std::min(s.a.x, s.b.x), std::min(s.a.y, s.b.y) },
      { std::max(s.a.x, s.b.x), std::max(s.a.y, s.b.y) }, [&](std::size_t h) {
        // A chord's ends are boundary vertices, which lie on no other chord: meeting
        // elsewhere is crossing.
        if (SegmentsCross(s, horizontal[h]))
        {
          meetings.emplace_back(h, v);
        }
      });
  }
  const std::vector<bool> chosen = LargestDisjointChords(chords[0].size(), chords[1].size(), meetings);

  std::vector<bool> resolved(reflexCount, false);
  for (int orientation : { 0, 1 })
  {
    const std::size_t offset = orientation == 0 ? 0 : chords[0].size();
    for (std::size_t c = 0; c < chords[orientation].size(); ++c)
    {
      if (!chosen[offset + c])
      {
        continue;
      }
      const Chord& chord = chords[orientation][c];
      resolved[chord.a] = resolved[chord.b] = true;
      const FarEnd end{ this->Reflex[chord.b], 0.0 };
      diagram.splitLines.push_back(
        this->MakeLine(this->Reflex[chord.a], end, this->Factor(this->Reflex[chord.a], end), true));
    }
  }
  // One cut from each reflex vertex left, along its shorter extension that may end where
  // it does, stopped at the first line it meets. Of extensions equally long (common on
  // grids), the first, whatever rounding makes of them.
  for (std::size_t r = 0; r < reflexCount; ++r)
  {
    if (resolved[r])
    {
      continue;
    }
    const std::size_t g = this->Reflex[r];
    const Extension* shorter = nullptr;
    for (const auto& extension : extensions[r])
    {
      if (extension && !(extension->end.t > 0.0 && this->Edges.EdgeFrozenAt(extension->end.segment)) &&
        (!shorter || extension->length < (1.0 - 1e-9) * shorter->length))
      {
        shorter = &*extension;
      }
    }
    if (!shorter)
    {
      const Point2 p = this->Edges.Position(g);
      std::ostringstream s;
      s << "reflex vertex " << this->Edges.LocalIndex(g) << " of loop " << this->Edges.LoopOf(g)
        << " at (" << p.x << ", " << p.y
        << ") in the face's plane has no cut into rectangles: both extensions of its edges "
           "end inside frozen edges";
      throw InputError(s.str());
    }
    diagram.splitLines.push_back(this->MakeLine(g, shorter->end, this->Factor(g, shorter->end), false));
  }
  // Every part is a rectangle now, so every hole is joined: no bridge is needed.
  this->MergeCloseEnds(diagram.splitLines);
  StopAtEarlierLines(diagram.splitLines);
  this->CountParts(diagram);
  return diagram;
}

void DiagramBuilder::StopAtEarlierLines(std::vector<SplitLine>& lines)
{
  // Lines only get shorter, so a grid of the full extensions finds every candidate.
  std::vector<Segment2> full;
  full.reserve(lines.size());
  for (const SplitLine& line : lines)
  {
    full.push_back({ line.start, line.end });
  }
  const SegmentGrid grid(full);
  // Crossings within rounding of a line's end (relative to the face) are the line reaching
  // that end: a cut there would leave a sliver of a segment.
  const double tolerance = 1e-9 * this->Edges.CharacteristicLength;
  for (std::size_t i = 0; i < lines.size(); ++i)
  {
    SplitLine& line = lines[i];
    const Point2 d = line.end - line.start;
    const double alongTolerance = tolerance / Length(d); // as a fraction of the line
    double nearest = 1.0; // the first crossing, as a fraction of the line
    std::size_t hitLine = SplitLine::NoLine;
    grid.VisitBox({ std::min(line.start.x, line.end.x), std::min(line.start.y, line.end.y) },
      { std::max(line.start.x, line.end.x), std::max(line.start.y, line.end.y) },
      [&](std::size_t j) {
        // Only earlier lines, and not the other extension of the same vertex; strictly
        // inside both (exactly): lines that merely share an end do not stop each other.
        if (j >= i || lines[j].from == line.from ||
          !SegmentsCross({ line.start, line.end }, { lines[j].start, lines[j].end }))
        {
          return;
        }
        const Point2 e = lines[j].end - lines[j].start;
        const double acrossTolerance = tolerance / Length(e);
        const double denominator = Cross(d, e);
        const double along = Cross(lines[j].start - line.start, e) / denominator;
        const double across = Cross(lines[j].start - line.start, d) / denominator;
        if (along > alongTolerance && along < nearest - alongTolerance && across > acrossTolerance &&
          across < 1.0 - acrossTolerance)
        {
          nearest = along;
          hitLine = j;
        }
      });
    if (hitLine != SplitLine::NoLine)
    {
      line.end = line.start + nearest * d;
      line.endsOnLine = hitLine;
      line.factor = SplitLineFactor(line.start, line.end, this->Edges.EdgesAt(this->Edges.Global(line.from)),
        { lines[hitLine].start - line.end, lines[hitLine].end - line.end }, this->Options.angleWeight,
        this->Options.lengthWeight, this->Edges.CharacteristicLength);
    }
  }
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

void DiagramBuilder::CountParts(NotchDiagram& diagram) const
{
  // Each line adds a part, each crossing of two lines another, and each line that joins
  // two boundary components (a hole to the rest) adds none.
  const std::size_t loops = this->Edges.LoopCount();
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
  const SegmentGrid grid(segments);
  for (std::size_t i = 0; i < lines; ++i)
  {
    const Segment2& s = segments[i];
    grid.VisitBox({ std::min(s.a.x, s.b.x), std::min(s.a.y, s.b.y) },
      { std::max(s.a.x, s.b.x), std::max(s.a.y, s.b.y) }, [&](std::size_t j) {
        const auto& split = diagram.splitLines;
        if (j <= i || split[i].endsOnLine == j || split[j].endsOnLine == i)
        {
          return; // a line ending on another is no crossing
        }
        // Proper crossings only: lines sharing an end vertex do not add a part.
        if (SegmentsCross(s, segments[j]))
        {
          ++crossings;
          join(loops + i, loops + j);
        }
      });
  }
  std::set<std::size_t> components;
  for (std::size_t l = 0; l < loops; ++l)
  {
    components.insert(find(l));
  }
  const std::size_t joins = loops - components.size();
  diagram.partCount = 1 + lines + diagram.bridges.size() + crossings - joins;
}

} // namespace

double SplitLineFactor(Point2 start, Point2 end, const std::pair<Point2, Point2>& startEdges,
  const std::pair<Point2, Point2>& endEdges, double angleWeight, double lengthWeight,
  double characteristicLength)
{
  return FactorOfUnitEdges(end - start,
    { Unit(startEdges.first), Unit(startEdges.second), Unit(endEdges.first), Unit(endEdges.second) },
    angleWeight, lengthWeight, characteristicLength);
}

NotchDiagram BuildNotchDiagram(const MarkedFace& face, const NotchDiagramOptions& options,
  const std::vector<bool>& frozenLoops, const std::vector<FrozenEdge>& frozenEdges,
  const ProgressCallback& progress)
{
  if (!(options.elementSize > 0.0) || !std::isfinite(options.elementSize))
  {
    throw InputError("ElementSize must be a positive number");
  }
  // NaN passes VTK's clamped set macros: every range is checked here.
  auto refuse = [](const char* name, double value, const char* range) {
    std::ostringstream s;
    s << name << " must lie in " << range << ", got " << value;
    throw InputError(s.str());
  };
  if (!(options.splitAngleTolerance >= 0.0 && options.splitAngleTolerance < 90.0))
  {
    refuse("SplitAngleTolerance", options.splitAngleTolerance, "[0, 90) degrees");
  }
  if (!(options.angleWeight >= 0.0 && std::isfinite(options.angleWeight)))
  {
    refuse("AngleWeight", options.angleWeight, "[0, inf)");
  }
  if (!(options.lengthWeight >= 0.0 && std::isfinite(options.lengthWeight)))
  {
    refuse("LengthWeight", options.lengthWeight, "[0, inf)");
  }
  if (std::isnan(options.minEdgeEndDistance))
  {
    refuse("MinEdgeEndDistance", options.minEdgeEndDistance, "[0, inf), or < 0 for ElementSize");
  }
  MarkedFace split = face;
  SplitSmoothHoles(split, options.smoothHoleSplits);
  ReportProgress(progress, 0.02);
  DiagramBuilder builder(split, options, frozenLoops, frozenEdges, progress);
  ReportProgress(progress, 0.1);
  NotchDiagram diagram = options.type == DiagramType::Dent ? builder.Dent()
    : options.type == DiagramType::MinimumRectangles      ? builder.Rectangles()
                                                          : builder.Notch();
  diagram.face = std::move(split);
  ReportProgress(progress, 1.0);
  return diagram;
}

} // namespace ags
