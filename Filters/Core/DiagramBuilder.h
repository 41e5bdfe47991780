// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file DiagramBuilder.h
 * @brief The search that stage 2's three diagrams share (a private header of the core): the
 * face's boundary with the wedge and resolving sector of each node, eqn (5), visibility,
 * the nearest-candidate search, edge extensions, and the lines' ends and part count.
 */
#ifndef ags_DiagramBuilder_h
#define ags_DiagramBuilder_h

#include "FaceBoundary.h"
#include "NotchDiagram.h"
#include "SegmentGrid.h"
#include "SegmentTree.h"

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <tuple>
#include <utility>
#include <vector>

namespace ags
{
namespace diagram
{

/// `v` scaled to length 1 (the zero vector stays).
inline Point2 Unit(Point2 v)
{
  const double length = Length(v);
  return length > 0.0 ? (1.0 / length) * v : v;
}

/// W values compared at 1e-9: nearly equal lines are told apart by their place on the
/// boundary, not by rounding, so that the choice does not depend on the face's placement.
inline long long Quantized(double factor)
{
  return std::llround(factor * 1e9);
}

/// Eqn (5) from the line's vector and the unit directions of the edges at its two ends.
inline double FactorOfUnitEdges(Point2 line, const std::array<Point2, 4>& unitEdges, double angleWeight,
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
inline bool WithinReach(double distance, double radius)
{
  return distance <= (1.0 + 1e-9) * radius;
}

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

/// The parts the diagram's lines and bridges cut a face of `loops` loops into, on `threads`
/// threads (NotchDiagramOptions::threads).
std::size_t PartsOf(const NotchDiagram& diagram, std::size_t loops, unsigned threads);

/// One face's boundary made ready for the search (per node: wedges, resolving sectors, unit
/// edge directions; the segments in a tree for the nearest-first search), with the search
/// and the steps that the three diagrams share.
class DiagramBuilder
{
public:
  DiagramBuilder(const MarkedFace& face, const NotchDiagramOptions& options,
    const std::vector<bool>& frozenLoops, const std::vector<FrozenEdge>& frozenEdges,
    const ProgressCallback& progress);

private:
  /// The three diagrams, each in a file of its own, build on the search below.
  friend NotchDiagram BuildNotch(DiagramBuilder& builder);
  friend NotchDiagram BuildDent(DiagramBuilder& builder);
  friend NotchDiagram BuildMinimumRectangles(DiagramBuilder& builder);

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
  /// on an edge, misses it and may run along the edge after it) but the ends of a foot's own
  /// segment at the foot. Safe on several threads.
  bool Visible(std::size_t from, const FarEnd& end) const;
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
  /// The foot of node g's orthogonal projection on segment s, on an end of the segment
  /// within rounding; none where it falls outside the segment or s is one of g's own.
  std::optional<FarEnd> OrthogonalFoot(std::size_t g, std::size_t s) const;
  /// Whether a foot lies on a vertex node (an end of a geometric edge).
  bool FootOnVertex(const FarEnd& foot) const;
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
    std::vector<Found>& found, std::vector<Ranked>& ordered) const;
  /// The directions that resolve reflex node g, read once for a search's many box tests.
  struct ResolvingSector
  {
    Point2 apex;
    Point2 first; ///< the rays bounding the directions, counter-clockwise
    Point2 last;
    double placeMargin; ///< the rounding of the apex's place
    bool convex;        ///< at most a half-turn: only then are boxes pruned
    /// Whether a box may hold points in the directions that resolve the node (a
    /// conservative test: the two half-planes of a sector up to a half-turn, with a margin).
    bool MayResolve(Point2 low, Point2 high) const
    {
      if (!this->convex)
      {
        return true;
      }
      // Outside when every corner is beyond one bounding ray's line, by more than a margin
      // (a millionth of a radian, and rounding) that keeps every direction Resolves accepts.
      bool insideFirst = false;
      bool insideLast = false;
      for (const Point2 corner : { low, high, Point2{ low.x, high.y }, Point2{ high.x, low.y } })
      {
        const Point2 d = corner - this->apex;
        const double margin = 1e-6 * (std::fabs(d.x) + std::fabs(d.y)) + this->placeMargin;
        insideFirst = insideFirst || Cross(this->first, d) >= -margin;
        insideLast = insideLast || Cross(d, this->last) >= -margin;
        if (insideFirst && insideLast)
        {
          return true; // the other corners cannot change it
        }
      }
      return false;
    }
  };
  ResolvingSector SectorOf(std::size_t g) const
  {
    const SectorRays& rays = this->Rays[this->ReflexSlot[g]];
    const Point2 v = this->Edges.Position(g);
    return { v, rays.first, rays.last, 1e-12 * (std::fabs(v.x) + std::fabs(v.y)), rays.convex };
  }
  /// Where the far ends that CandidatesOfSegment may take from segment s lie, the least
  /// angle term at the nodes among them, and the direction of the segment's normal (the
  /// line to a foot runs along it).
  SegmentTree::Reach ReachOfSegment(std::size_t s) const;
  /// Whether a subtree of boxes [low, high] and `reach` may give reflex node g a line with
  /// a W below `threshold` (a lower bound: the angle floor at g, the least angle term at
  /// the far end, zero for a foot inside a segment, and the length to the nearest point).
  bool MayBeat(std::size_t g, double angleFloor, Point2 low, Point2 high, const SegmentTree::Reach& reach,
    double threshold) const;
  /// The W of the line from g to `end` when that line is admissible and its W is below
  /// `below` (with keepCandidates, every admissible line counts).
  std::optional<double> Evaluate(std::size_t g, const FarEnd& end, double below) const;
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
  /// The diagram's partCount, where the options ask for it.
  void CountParts(NotchDiagram& diagram) const;
  /// Frees what only the searches and Extend read (the tree, the per-node wedges and unit
  /// edges, the reflex vertices' sectors) once they are done: at 10^6 vertices, about 150
  /// MiB that would otherwise set stage 2's peak while the lines are written.
  void FreeSearch();
  /// Where the extension of an edge from node g in `direction` (a unit vector) first meets
  /// the boundary, within four characteristic lengths; none when it does not enter the face.
  /// A slanted one walks the segment tree: not after FreeSearch.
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
  /// The last steps of the dent and minimum-rectangle diagrams, whose lines are edge
  /// extensions: close ends merged, each line stopped at the first earlier line it crosses,
  /// and the parts counted.
  void EndExtensions(NotchDiagram& diagram) const;
  /// Cuts each dent line at the first earlier line it crosses (paper 4.2: extensions stop
  /// where they meet the boundary or each other); returns the pairs of lines, as cut, that
  /// may meet (NotchDiagram::meetingLines).
  std::vector<std::pair<std::size_t, std::size_t>> StopAtEarlierLines(std::vector<SplitLine>& lines) const;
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
  /// Names places of the face's plane in messages by their (x, y, z).
  const PlaceNamer PlaceName;
  FaceBoundary Edges;
  double MaxResolvedAngle;
  const double MinEndDistance;
  /// The boundary segments again, with each subtree's Reach, for the nearest-first search
  /// and the visibility test (the grid serves the box queries of extensions and bridges).
  SegmentTree Tree;
  std::vector<std::size_t> Reflex;
  /// Per node, its index in Reflex where it is a reflex vertex: the sector arrays below are
  /// kept for those only (half of a skyline's nodes, and 72 bytes each).
  std::vector<std::uint32_t> ReflexSlot;
  std::vector<Wedge> Wedges; ///< per node
  std::vector<std::pair<Point2, Point2>> UnitEdges; ///< per node: EdgesAt, as unit vectors
  /// Per reflex vertex (in Reflex's order), UnitSector: computed once, not per query, and
  /// shared by the threads of the search.
  std::vector<std::pair<Point2, Point2>> UnitSectors;
  /// Per reflex vertex (in Reflex's order), the rays that bound its resolving directions,
  /// counter-clockwise, and whether they are at most a half-turn apart (MayResolve prunes
  /// only then).
  struct SectorRays
  {
    Point2 first;
    Point2 last;
    bool convex = false;
  };
  std::vector<SectorRays> Rays;
};

} // namespace diagram
} // namespace ags

#endif
