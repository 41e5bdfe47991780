// SPDX-License-Identifier: GPL-3.0-or-later
#include "SubmapMesher.h"

#include "DisjointSets.h"
#include "IntervalAssignment.h"
#include "PartitionCheck.h"
#include "PatchSplits.h"
#include "Threads.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <numeric>
#include <optional>
#include <sstream>
#include <string>
#include <tuple>
#include <unordered_map>
#include <utility>

namespace ags
{
namespace
{

/// Seconds since the last lap, for the per-phase times benchmarks print.
class PhaseClock
{
public:
  double Lap()
  {
    const auto now = std::chrono::steady_clock::now();
    const double seconds = std::chrono::duration<double>(now - this->Last).count();
    this->Last = now;
    return seconds;
  }

private:
  std::chrono::steady_clock::time_point Last = std::chrono::steady_clock::now();
};

/// A polyline with its arclengths, for placing nodes by arclength and projecting points.
class Curve
{
public:
  explicit Curve(std::vector<Point2> points)
    : Points(std::move(points))
    , At(Points.size(), 0.0)
  {
    for (std::size_t k = 1; k < this->Points.size(); ++k)
    {
      this->At[k] = this->At[k - 1] + ags::Length(this->Points[k] - this->Points[k - 1]);
    }
  }
  double Length() const { return this->At.back(); }
  Point2 Evaluate(double s) const
  {
    if (s <= 0.0)
    {
      return this->Points.front();
    }
    if (s >= this->Length())
    {
      return this->Points.back();
    }
    const std::size_t k = static_cast<std::size_t>(
      std::upper_bound(this->At.begin(), this->At.end(), s) - this->At.begin());
    const double span = this->At[k] - this->At[k - 1];
    const double t = span > 0.0 ? (s - this->At[k - 1]) / span : 0.0;
    return this->Points[k - 1] + t * (this->Points[k] - this->Points[k - 1]);
  }
  /// The arclength of the curve's point closest to p.
  double Project(const Point2& p) const
  {
    double best = -1.0;
    double bestDistance = 0.0;
    for (std::size_t k = 1; k < this->Points.size(); ++k)
    {
      const Point2 d = this->Points[k] - this->Points[k - 1];
      const double span = Dot(d, d);
      const double t = span > 0.0 ? std::clamp(Dot(p - this->Points[k - 1], d) / span, 0.0, 1.0) : 0.0;
      const double distance = ags::Length(this->Points[k - 1] + t * d - p);
      if (best < 0.0 || distance < bestDistance)
      {
        bestDistance = distance;
        best = this->At[k - 1] + t * (this->At[k] - this->At[k - 1]);
      }
    }
    return best;
  }

private:
  std::vector<Point2> Points;
  std::vector<double> At;
};

/// How much a primitive's spoke count matters beside an edge's.
constexpr double SpokeImportance = 1.0;

/// Kinks of a map's side that SplitAtKinks cuts (degrees the boundary turns by): milder
/// ones lean a map's lines by little; sharper ones are corners.
constexpr double KinkMildest = 12.0;
constexpr double KinkSharpest = 35.0;
/// The largest vertex angle that SplitThinReflexVertices cuts across (degrees): stage 3
/// leaves reflex vertices up to 180 + SplitAngleTolerance (5 by default); larger ones are
/// facets of holes and fillets, whose cuts across thin places made other faces fold
/// (arcs:1:0:1857 of the property test).
constexpr double ThinReflexLargest = 190.0;
/// The reflex vertices SplitReflexVertices cuts (degrees): stage 3's virtual faces keep
/// vertices up to 228 where split lines meet the facets of holes, whose cuts made filleted
/// faces fold (from 200 up: 3 of the property test's 10,000 faces; from 215: 1). Its cuts
/// leave both sides within stage 2's split-line tolerance where one does.
constexpr double ReflexCutLargest = 230.0;
constexpr double ReflexCutResolved = 185.0;
/// Where a face folds, its points of ThinReflexLargest to ReflexCutLargest closer than this
/// many element sizes to a folded quad are cut in turn (MeshSubmap), the nearest this many.
constexpr double FoldCutReach = 2.0;
constexpr std::size_t FoldCutCandidates = 8;
/// A face with fewer than three corners below this (degrees) becomes an O-grid.
constexpr double RoundFaceCornerAngle = 150.0;
/// ... or, where the O-grids leave quads tangled, none of them sharper than this (degrees):
/// a thin triangle of 5, 11 and 154 degrees is no oval (MeshSubmap).
constexpr double RoundFaceSharpestCorner = 45.0;
/// A triangle's corner this close to 90 degrees is right (SplitRightTriangles), and its
/// legs at least this many element sizes long are split.
constexpr double RightCornerTolerance = 10.0;
constexpr double RightTriangleShortestLeg = 6.0;
/// Edges (or faces) between progress reports (and abort checks) in the loops over them.
constexpr std::size_t EdgesPerReport = 4096;

/// The number of cells of sizes varying linearly from startSize to endSize that fit.
double TargetCount(double length, double startSize, double endSize)
{
  if (std::fabs(endSize - startSize) <= 1e-12 * startSize)
  {
    return length / startSize;
  }
  return length * std::log(endSize / startSize) / (endSize - startSize);
}

/// The uses of face side j: from corner j up to corner j + 1.
std::vector<EdgeUse> SideUses(const TopologyFace& face, std::size_t j)
{
  const std::size_t m = face.uses.size();
  const std::size_t k = face.corners.size();
  const std::size_t begin = face.corners[j];
  const std::size_t end = face.corners[(j + 1) % k];
  std::vector<EdgeUse> uses;
  for (std::size_t i = begin; uses.empty() || i != end; i = (i + 1) % m)
  {
    uses.push_back(face.uses[i]);
  }
  return uses;
}

/// Per edge, the ids of its nodes from its start vertex to its end vertex (slots before
/// the nodes exist, mesh nodes after).
using EdgeNodeIds = std::vector<std::vector<std::size_t>>;

/// The ids along a side, each shared vertex once.
std::vector<std::size_t> SideIds(const EdgeNodeIds& ids, const std::vector<EdgeUse>& uses)
{
  std::vector<std::size_t> side;
  for (const EdgeUse& use : uses)
  {
    const std::vector<std::size_t>& edge = ids[use.edge];
    const std::size_t skip = side.empty() ? 0 : 1;
    if (use.forward)
    {
      side.insert(side.end(), edge.begin() + static_cast<std::ptrdiff_t>(skip), edge.end());
    }
    else
    {
      side.insert(side.end(), edge.rbegin() + static_cast<std::ptrdiff_t>(skip), edge.rend());
    }
  }
  return side;
}

/// Adds coefficient * (the counts of the side's edges) to an equality.
void AddSide(IntervalEquality& equality, const std::vector<EdgeUse>& uses, int coefficient)
{
  for (const EdgeUse& use : uses)
  {
    equality.terms.push_back({ use.edge, coefficient });
  }
}

/// Merges the terms of one variable and drops those that cancel (an edge on two sides).
void MergeTerms(IntervalEquality& equality)
{
  std::vector<IntervalTerm>& terms = equality.terms;
  std::sort(terms.begin(), terms.end(),
    [](const IntervalTerm& a, const IntervalTerm& b) { return a.variable < b.variable; });
  std::size_t kept = 0;
  for (std::size_t t = 0; t < terms.size();)
  {
    IntervalTerm merged = terms[t];
    for (++t; t < terms.size() && terms[t].variable == merged.variable; ++t)
    {
      merged.coefficient += terms[t].coefficient;
    }
    if (merged.coefficient != 0)
    {
      terms[kept++] = merged;
    }
  }
  terms.resize(kept);
}

double PolylineLength(const std::vector<Point2>& points)
{
  double length = 0.0;
  for (std::size_t k = 1; k < points.size(); ++k)
  {
    length += Length(points[k] - points[k - 1]);
  }
  return length;
}

/// Where an equality comes from, for naming it in an error (names are made only then).
struct EqualityOrigin
{
  enum Kind
  {
    FrozenGroup, ///< `item` is the group, `count` its frozen count
    MapSides,    ///< sides `side` and `side` + 2 of face `item`
    PrimitiveSide ///< side `side` of face `item`, a primitive of `count` sides
  } kind = MapSides;
  std::size_t item = 0;
  std::size_t side = 0;
  long long count = 0;
};

/// The interval problem of the topology: one variable per edge, then the spokes of the
/// polygon primitives; `firstSpoke` gets each face's first spoke variable.
struct IntervalSetup
{
  IntervalProblem problem;
  std::vector<std::size_t> firstSpoke;
  std::vector<EqualityOrigin> equalityOrigins;
};

std::string EqualityName(const EqualityOrigin& origin, const ItemNamer& faceName)
{
  switch (origin.kind)
  {
    case EqualityOrigin::FrozenGroup:
      return "the frozen count " + std::to_string(origin.count) + " of input edge " + std::to_string(origin.item);
    case EqualityOrigin::MapSides:
      return "the opposite sides " + std::to_string(origin.side) + " and " + std::to_string(origin.side + 2) +
        " of " + NameOf(faceName, "virtual face", origin.item);
    case EqualityOrigin::PrimitiveSide:
      break;
  }
  return "side " + std::to_string(origin.side) + " of the " + std::to_string(origin.count) +
    "-sided primitive of " + NameOf(faceName, "virtual face", origin.item);
}

/// `fewest`: per edge, the fewest cells it may have (empty: one).
IntervalSetup SetUpIntervals(const SubmapTopology& topology, const std::vector<EdgeDescription>& described,
  const std::vector<int>& fewest, const ProgressCallback& progress)
{
  // Abort checks only (a 10^6-vertex skyline's set-up takes some 0.2 s).
  const LoopProgress edgeChecks(progress, topology.edges.size(), 0.0, 0.0, EdgesPerReport);
  const LoopProgress faceChecks(progress, topology.faces.size(), 0.0, 0.0, EdgesPerReport);
  IntervalSetup setup;
  const DestroyedApartOnThrow<IntervalSetup> setupOnAbort(setup);
  IntervalProblem& problem = setup.problem;
  std::map<long long, std::vector<std::size_t>> frozenGroups;
  problem.variables.reserve(topology.edges.size());
  for (std::size_t e = 0; e < topology.edges.size(); ++e)
  {
    edgeChecks(e);
    const EdgeDescription& edge = described[e];
    IntervalVariable variable;
    variable.target = std::max(TargetCount(PolylineLength(edge.curve), edge.startSize, edge.endSize), 1e-3);
    // Relative deviations, so that long edges give way.
    variable.weight = edge.importance / variable.target;
    variable.lower = fewest.empty() ? 1 : fewest[e];
    problem.variables.push_back(variable);
    if (edge.frozenGroup >= 0)
    {
      frozenGroups[edge.frozenGroup].push_back(e);
    }
  }
  for (const auto& [group, edges] : frozenGroups)
  {
    const int count = described[edges[0]].frozenCount;
    if (edges.size() == 1)
    {
      problem.variables[edges[0]].lower = count;
      problem.variables[edges[0]].upper = count;
      continue;
    }
    IntervalEquality equality;
    for (std::size_t e : edges)
    {
      equality.terms.push_back({ e, 1 });
    }
    equality.rhs = count;
    problem.equalities.push_back(std::move(equality));
    setup.equalityOrigins.push_back({ EqualityOrigin::FrozenGroup, static_cast<std::size_t>(group), 0, count });
  }
  setup.firstSpoke.assign(topology.faces.size(), 0);
  for (std::size_t f = 0; f < topology.faces.size(); ++f)
  {
    faceChecks(f);
    const TopologyFace& face = topology.faces[f];
    if (face.type == PatchType::Map)
    {
      for (std::size_t j = 0; j < 2; ++j)
      {
        IntervalEquality equality;
        AddSide(equality, SideUses(face, j), 1);
        AddSide(equality, SideUses(face, j + 2), -1);
        MergeTerms(equality);
        problem.equalities.push_back(std::move(equality));
        setup.equalityOrigins.push_back({ EqualityOrigin::MapSides, f, j, 0 });
      }
      continue;
    }
    // Side j of a primitive is cut where spokes j - 1 and j + 1 meet: n_j = s_(j-1) + s_(j+1).
    // A spoke runs from a side to the centre, about the face's inradius (twice its area
    // over its perimeter), and its count is weighed against that: without it, the sides'
    // counts alone set the spokes', and long spokes of short cells fill the face too finely.
    const std::size_t k = face.corners.size();
    double twiceArea = 0.0;
    double perimeterCells = 0.0;
    double perimeter = 0.0;
    const Point2 origin = topology.points[topology.edges[face.uses[0].edge].points[0]];
    for (const EdgeUse& use : face.uses)
    {
      const std::vector<std::size_t> chain = PointsOfUse(topology, use);
      for (std::size_t p = 1; p < chain.size(); ++p)
      {
        twiceArea += Cross(topology.points[chain[p - 1]] - origin, topology.points[chain[p]] - origin);
      }
      perimeter += topology.edges[use.edge].length;
      perimeterCells += problem.variables[use.edge].target;
    }
    const double spokeCells = std::max(twiceArea / perimeter * perimeterCells / perimeter, 1.0);
    setup.firstSpoke[f] = problem.variables.size();
    for (std::size_t j = 0; j < k; ++j)
    {
      IntervalVariable spoke;
      spoke.target = spokeCells;
      spoke.weight = SpokeImportance / spoke.target;
      problem.variables.push_back(spoke);
    }
    for (std::size_t j = 0; j < k; ++j)
    {
      IntervalEquality equality;
      AddSide(equality, SideUses(face, j), 1);
      equality.terms.push_back({ setup.firstSpoke[f] + (j + k - 1) % k, -1 });
      equality.terms.push_back({ setup.firstSpoke[f] + (j + 1) % k, -1 });
      MergeTerms(equality);
      problem.equalities.push_back(std::move(equality));
      setup.equalityOrigins.push_back({ EqualityOrigin::PrimitiveSide, f, j, static_cast<long long>(k) });
    }
  }
  return setup;
}

/// The quads of the mesh the interval counts `counts` (one per variable of `setup`: the
/// targets before the assignment, its counts after) give: a map face gets the product of its
/// two side counts, a primitive the products of neighbouring spokes (the patch at a corner
/// spans the two spokes beside it). Asks `progress` every few thousand faces whether to go on.
template <typename Count>
double MeshQuadCount(const SubmapTopology& topology, const IntervalSetup& setup, const std::vector<Count>& counts,
  const ProgressCallback& progress)
{
  double quads = 0.0;
  const LoopProgress checks(progress, topology.faces.size(), 0.0, 0.0, EdgesPerReport);
  for (std::size_t f = 0; f < topology.faces.size(); ++f)
  {
    checks(f);
    const TopologyFace& face = topology.faces[f];
    if (face.type == PatchType::Map)
    {
      double sides[2] = { 0.0, 0.0 };
      for (std::size_t j = 0; j < 2; ++j)
      {
        for (const EdgeUse& use : SideUses(face, j))
        {
          sides[j] += static_cast<double>(counts[use.edge]);
        }
      }
      quads += sides[0] * sides[1];
      continue;
    }
    const std::size_t k = face.corners.size();
    for (std::size_t j = 0; j < k; ++j)
    {
      quads += static_cast<double>(counts[setup.firstSpoke[f] + j]) *
        static_cast<double>(counts[setup.firstSpoke[f] + (j + k - 1) % k]);
    }
  }
  return quads;
}

/// The nodes of that mesh, at most: by Euler's formula a quad mesh of a face without holes
/// has quads + boundary segments / 2 + 1 nodes (one fewer per hole).
template <typename Count>
double MeshNodeCount(const SubmapTopology& topology, const IntervalSetup& setup, const std::vector<Count>& counts,
  const ProgressCallback& progress)
{
  double nodes = 1.0 + MeshQuadCount(topology, setup, counts, progress);
  for (std::size_t e = 0; e < topology.edges.size(); ++e)
  {
    if (topology.edges[e].useCount == 1)
    {
      nodes += 0.5 * static_cast<double>(counts[e]);
    }
  }
  return nodes;
}

/// Throws InputError when a mesh of about `nodes` nodes is past options.maximumNodeCount, or
/// past the node ids a Quad holds.
void CheckNodeBudget(double nodes, const SubmapOptions& options)
{
  const std::size_t limit =
    std::min<std::size_t>(options.maximumNodeCount, std::numeric_limits<Quad::value_type>::max());
  if (nodes > static_cast<double>(limit))
  {
    std::ostringstream s;
    s << "the element size " << options.elementSize << " is too small: the mesh would need about "
      << nodes << " nodes, above the limit of " << limit
      << " (MaximumNodeCount, shared by the faces); increase the element size or MaximumNodeCount";
    throw InputError(s.str());
  }
}

/// The most anchors that can hold together: strictly increasing with their indices, each
/// inside the edge, with room for the cells between them. A grid line through a chain of
/// curved or slanted maps can end at vertices far from the edge, whose projections fall out
/// of order; taking anchors first come first served let one such anchor squeeze a dozen
/// nodes into a hundredth of the edge (a fan of folded quads beside a fillet).
std::vector<std::pair<int, double>> ConsistentAnchors(
  std::vector<std::pair<int, double>> anchors, int count, double length)
{
  const double room = 1e-3 * length / count;
  anchors.erase(std::remove_if(anchors.begin(), anchors.end(),
                  [&](const std::pair<int, double>& a) { return !(a.second > room && a.second < length - room); }),
    anchors.end());
  // Longest chain by patience sorting; within one index the larger position comes first,
  // so that no chain takes two anchors of one index.
  std::sort(anchors.begin(), anchors.end(), [](const std::pair<int, double>& a, const std::pair<int, double>& b) {
    return a.first != b.first ? a.first < b.first : a.second > b.second;
  });
  std::vector<std::size_t> tails;                              // per chain length - 1: its last anchor
  std::vector<std::size_t> previous(anchors.size(), SIZE_MAX); // per anchor: the one before it
  for (std::size_t a = 0; a < anchors.size(); ++a)
  {
    const auto longer = std::partition_point(tails.begin(), tails.end(),
      [&](std::size_t t) { return anchors[t].second + room < anchors[a].second; });
    if (longer != tails.begin())
    {
      previous[a] = *(longer - 1);
    }
    if (longer == tails.end())
    {
      tails.push_back(a);
    }
    else
    {
      *longer = a;
    }
  }
  std::vector<std::pair<int, double>> kept;
  for (std::size_t a = tails.empty() ? SIZE_MAX : tails.back(); a != SIZE_MAX; a = previous[a])
  {
    kept.push_back(anchors[a]);
  }
  std::reverse(kept.begin(), kept.end());
  return kept;
}

/// Arclength positions of an edge's nodes: graded by its end sizes between anchors, the
/// positions that line its grid lines up with vertices elsewhere in their chain of maps.
std::vector<double> PlaceNodes(const Curve& curve, int count, const EdgeDescription& edge,
  const std::vector<std::pair<int, double>>& anchors)
{
  const double length = curve.Length();
  auto sizeAt = [&](double s) { return edge.startSize + (edge.endSize - edge.startSize) * s / length; };
  std::vector<std::pair<int, double>> kept{ { 0, 0.0 } };
  for (const std::pair<int, double>& anchor : ConsistentAnchors(anchors, count, length))
  {
    kept.push_back(anchor);
  }
  kept.emplace_back(count, length);
  std::vector<double> positions(static_cast<std::size_t>(count) + 1, 0.0);
  for (std::size_t a = 1; a < kept.size(); ++a)
  {
    const auto [from, start] = kept[a - 1];
    const auto [to, end] = kept[a];
    const std::vector<double> part = GradedPositions(end - start, to - from, sizeAt(start), sizeAt(end));
    for (int k = 0; k <= to - from; ++k)
    {
      positions[static_cast<std::size_t>(from + k)] = start + part[static_cast<std::size_t>(k)];
    }
  }
  positions.back() = length;
  return positions;
}

/// Grid lines that lean by more than this (degrees) from square to the side they start
/// from are straightened where a boundary edge lets them.
constexpr double StraightLineLean = 1.0;
/// A foot counts as straight across where the line to it is square to the side it starts
/// from within this (degrees).
constexpr double SquareFootTolerance = 2.0;
/// Straightened lines leave every cell of their edge at least this share of its size.
constexpr double StraightenedCellShare = 0.6;

/// Where a map's side lies parallel to the opposite one, linear interpolation between two
/// sides of different lengths leans all its grid lines (a trapezoid with one slanted side,
/// v_notch's upper halves); only the cells beside the slanted side need to. So each
/// interior node of a boundary edge (free to slide: its own face is the only one it shapes)
/// whose grid line leans moves to the foot of the line's node on the opposite side, where
/// that foot is straight across and every cell keeps its share of the edge's size, when
/// the nodes that can do so follow one another from an end of the edge; the nodes beyond
/// are spaced by size. Edges with vertex anchors or a size of the user's own keep their
/// nodes, and so does a node whose opposite node may slide too (neither side is the one to
/// follow), and so do sides that are not straight or not parallel. Lines square already
/// (every rectilinear face's) are not touched.
void StraightenAcrossParallelSides(const SubmapTopology& topology, const std::vector<int>& counts,
  const std::vector<EdgeDescription>& described, const std::vector<bool>& anchored,
  const EdgeNodeIds& edgeNodes, std::vector<Point2>& nodes)
{
  // Per node of a side (as SideIds lists them): its edge and its index along the edge.
  auto placesOf = [&](const std::vector<EdgeUse>& uses) {
    std::vector<std::pair<std::size_t, int>> places;
    for (const EdgeUse& use : uses)
    {
      const int count = counts[use.edge];
      for (int i = places.empty() ? 0 : 1; i <= count; ++i)
      {
        places.emplace_back(use.edge, use.forward ? i : count - i);
      }
    }
    return places;
  };
  auto slides = [&](const std::pair<std::size_t, int>& place) {
    const auto& [e, i] = place;
    return topology.edges[e].useCount == 1 && !anchored[e] && i > 0 && i < counts[e];
  };
  // Moved only where it has no size of the user's own (more important than the global
  // size), which holds along its whole length.
  auto moves = [&](const std::pair<std::size_t, int>& place) {
    return slides(place) && described[place.first].importance <= 1.0;
  };
  struct Target
  {
    int index;    ///< of the node along its edge
    Point2 to;    ///< the opposite node on its grid line
    Point2 along; ///< the opposite side's direction there
  };
  std::vector<std::vector<Target>> targets(topology.edges.size());
  const double leaning = std::sin(StraightLineLean * Pi / 180.0);
  const double square = std::sin(SquareFootTolerance * Pi / 180.0);
  // Whether a side's nodes lie on the line through its ends (to rounding).
  auto straight = [&](const std::vector<std::size_t>& ids) {
    const Point2 from = nodes[ids.front()];
    const Point2 chord = nodes[ids.back()] - from;
    return std::all_of(ids.begin(), ids.end(),
      [&](std::size_t id) { return std::fabs(Cross(chord, nodes[id] - from)) <= 1e-9 * Dot(chord, chord); });
  };
  for (const TopologyFace& face : topology.faces)
  {
    if (face.type != PatchType::Map)
    {
      continue;
    }
    for (std::size_t j = 0; j < 4; ++j)
    {
      const std::vector<EdgeUse> uses = SideUses(face, j);
      if (std::none_of(uses.begin(), uses.end(), [&](const EdgeUse& use) { return moves({ use.edge, 1 }); }))
      {
        continue; // no edge of the side may slide (most sides: the check costs little)
      }
      const std::vector<EdgeUse> oppositeUses = SideUses(face, (j + 2) % 4);
      const std::vector<std::size_t> side = SideIds(edgeNodes, uses);
      const std::vector<std::size_t> opposite = SideIds(edgeNodes, oppositeUses);
      const std::size_t n = side.size();
      if (!straight(side) || !straight(opposite) ||
        SineBetween(nodes[side.back()] - nodes[side.front()],
          nodes[opposite.front()] - nodes[opposite.back()]) > square)
      {
        continue; // only a straight side follows a straight, parallel one
      }
      const auto places = placesOf(uses);
      const auto oppositePlaces = placesOf(oppositeUses);
      for (std::size_t k = 1; k + 1 < n; ++k)
      {
        const std::size_t o = n - 1 - k;
        if (!moves(places[k]) || slides(oppositePlaces[o]))
        {
          continue;
        }
        const Point2 across = nodes[side[k]] - nodes[opposite[o]];
        const Point2 along = nodes[opposite[o - 1]] - nodes[opposite[o + 1]];
        if (std::fabs(Dot(across, along)) > leaning * Length(across) * Length(along))
        {
          targets[places[k].first].push_back({ places[k].second, nodes[opposite[o]], along });
        }
      }
    }
  }
  for (std::size_t e = 0; e < targets.size(); ++e)
  {
    if (targets[e].empty())
    {
      continue;
    }
    const Curve curve(described[e].curve);
    const int count = counts[e];
    const double length = curve.Length();
    const double least = StraightenedCellShare * std::min(described[e].startSize, described[e].endSize);
    std::sort(targets[e].begin(), targets[e].end(),
      [](const Target& a, const Target& b) { return a.index < b.index; });
    std::vector<std::pair<int, double>> feet;
    std::pair<int, double> last{ 0, 0.0 };
    for (const Target& target : targets[e])
    {
      const double s = curve.Project(target.to);
      const Point2 foot = curve.Evaluate(s) - target.to;
      const bool straight =
        std::fabs(Dot(foot, target.along)) <= square * Length(foot) * Length(target.along);
      if (straight && s - last.second >= (target.index - last.first) * least &&
        length - s >= (count - target.index) * least)
      {
        last = { target.index, s };
        feet.push_back(last);
      }
    }
    // Lines straight from one end of the edge on, one after another, the leaning ones left
    // beside the slant; feet here and there would lean the lines between them instead.
    const bool fromAnEnd = !feet.empty() &&
      feet.back().first - feet.front().first + 1 == static_cast<int>(feet.size()) &&
      (feet.front().first == 1 || feet.back().first == count - 1);
    if (!fromAnEnd)
    {
      continue;
    }
    const std::vector<double> positions = PlaceNodes(curve, count, described[e], feet);
    for (int k = 1; k < count; ++k)
    {
      const auto at = static_cast<std::size_t>(k);
      nodes[edgeNodes[e][at]] = curve.Evaluate(positions[at]);
    }
  }
}

/// The centre of the circle inscribed in the triangle abc.
Point2 Incentre(Point2 a, Point2 b, Point2 c)
{
  const double la = Length(c - b);
  const double lb = Length(a - c);
  const double lc = Length(b - a);
  return (1.0 / (la + lb + lc)) * (la * a + lb * b + lc * c);
}

/// Candidate centres per side of the cuts' triangle (barycentric steps of 1/CentreSteps).
constexpr int CentreSteps = 8;

/// A triangle primitive's centre. Each corner's patch (corner, cut, centre, cut) is convex
/// exactly when the centre lies beyond the line through its two cuts, so inside the
/// triangle of the cuts when it turns as the face does. The incentre of the face's corners
/// makes the spokes meet the sides near square where the cuts lie near the incircle's
/// tangent points; where the counts put them elsewhere (a right-angled tip's patch 6 cells
/// a side, its base corners' 3) it can leave a patch a dart, whose TFI folds. So the
/// centre is the point of the cuts' triangle (on a barycentric grid, the incentre too)
/// whose worst patch is best: by its smallest scaled Jacobian times the fourth root of its
/// cells' mean width over length (spoke j has spokes[j] cells; corner j's patch has
/// spokes[j - 1] cells along side j and spokes[j] along side j - 1), so that a centre
/// pressed against a side, squeezing a patch's cells, does not win by its angles alone
/// (arrow at 5: min scaled Jacobian 0.546 at the incentre, 0.707 by angles alone with cells
/// 3:1 at the base, 0.696 so with 2:1; with the square root, 0.618).
Point2 TriangleCentre(const std::array<Point2, 3>& corners, const std::array<Point2, 3>& cuts,
  const std::array<int, 3>& spokes)
{
  const auto worstPatch = [&](Point2 centre) {
    double worst = 1.0;
    for (std::size_t j = 0; j < 3; ++j)
    {
      const std::size_t previous = (j + 2) % 3;
      const double along = (Length(cuts[j] - corners[j]) + Length(cuts[previous] - centre)) / spokes[previous];
      const double across = (Length(centre - cuts[j]) + Length(corners[j] - cuts[previous])) / spokes[j];
      const double jacobian = QuadScaledJacobian(corners[j], cuts[j], centre, cuts[previous]);
      worst = std::min(worst, jacobian * std::pow(std::min(along, across) / std::max(along, across), 0.25));
    }
    return worst;
  };
  Point2 best = Incentre(corners[0], corners[1], corners[2]);
  double bestScore = worstPatch(best);
  for (int i = 1; i < CentreSteps; ++i)
  {
    for (int j = 1; i + j < CentreSteps; ++j)
    {
      const Point2 centre = (1.0 / CentreSteps) *
        (static_cast<double>(i) * cuts[0] + static_cast<double>(j) * cuts[1] +
          static_cast<double>(CentreSteps - i - j) * cuts[2]);
      const double score = worstPatch(centre);
      if (score > bestScore)
      {
        best = centre;
        bestScore = score;
      }
    }
  }
  return best;
}

double TwiceArea(const std::vector<Point2>& points, const std::vector<std::size_t>& loop)
{
  // From the first point: faces far from their frame's origin keep their digits.
  double twice = 0.0;
  const Point2 origin = points[loop[0]];
  for (std::size_t k = 1; k + 1 < loop.size(); ++k)
  {
    twice += Cross(points[loop[k]] - origin, points[loop[k + 1]] - origin);
  }
  return twice;
}

/// The face's loops: the edges that one cycle uses, chained. Throws InputError where they
/// do not chain into loops (a T-junction, or cycles that do not fit together).
std::vector<std::vector<std::size_t>> BoundaryLoops(std::size_t pointCount,
  const std::vector<std::vector<std::size_t>>& cycles, const ItemNamer& pointName)
{
  // Every segment of every cycle, sorted so that the uses of one edge are neighbours.
  struct Segment
  {
    std::size_t low, high, from, to;
  };
  std::vector<Segment> segments;
  for (std::size_t c = 0; c < cycles.size(); ++c)
  {
    const std::vector<std::size_t>& cycle = cycles[c];
    for (std::size_t k = 0; k < cycle.size(); ++k)
    {
      const std::size_t a = cycle[k];
      const std::size_t b = cycle[(k + 1) % cycle.size()];
      if (a >= pointCount)
      {
        throw InputError("virtual face " + std::to_string(c) + " refers to point " + std::to_string(a) +
          ", past the " + std::to_string(pointCount) + " points");
      }
      segments.push_back({ std::min(a, b), std::max(a, b), a, b });
    }
  }
  std::sort(segments.begin(), segments.end(), [](const Segment& x, const Segment& y) {
    return std::tie(x.low, x.high, x.from) < std::tie(y.low, y.high, y.from);
  });
  constexpr std::size_t None = static_cast<std::size_t>(-1);
  std::vector<std::size_t> next(pointCount, None); // along the boundary, once-used edges
  for (std::size_t first = 0; first < segments.size();)
  {
    std::size_t end = first + 1;
    while (end < segments.size() && segments[end].low == segments[first].low && segments[end].high == segments[first].high)
    {
      ++end;
    }
    const Segment& segment = segments[first];
    const std::size_t count = end - first;
    if (count > 2)
    {
      throw InputError("the edge from " + NameOf(pointName, "point", segment.from) + " to " +
        NameOf(pointName, "point", segment.to) + " belongs to " + std::to_string(count) + " virtual faces");
    }
    if (count == 2 && segments[first + 1].from == segment.from)
    {
      throw InputError("two virtual faces walk the edge from " + NameOf(pointName, "point", segment.from) +
        " to " + NameOf(pointName, "point", segment.to) + " the same way: one of them is turned over, so they do "
        "not partition a face");
    }
    if (count == 1)
    {
      if (next[segment.from] != None)
      {
        throw InputError("the virtual faces do not conform: the face's boundary branches at " +
          NameOf(pointName, "point", segment.from) + " (a point on one virtual face's edge but not its neighbour's?)");
      }
      next[segment.from] = segment.to;
    }
    first = end;
  }
  std::vector<std::vector<std::size_t>> loops;
  for (std::size_t start = 0; start < pointCount; ++start)
  {
    if (next[start] == None)
    {
      continue;
    }
    std::vector<std::size_t> loop{ start };
    while (true)
    {
      const std::size_t following = next[loop.back()];
      if (following == None)
      {
        throw InputError("the virtual faces do not conform: the face's boundary stops at " +
          NameOf(pointName, "point", loop.back()));
      }
      next[loop.back()] = None;
      if (following == loop.front())
      {
        break;
      }
      loop.push_back(following);
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

/// How far around a quad still tangled after its face's smoothing the second pass reaches,
/// in cells.
constexpr int TangleRings = 3;

/// Times a mesh with tangled quads is made again, its tangled faces' sizes halved.
constexpr int RefiningRounds = 2;

/// An edge whose count the chain of maps holds below this share of its target (of at least
/// HeldDownTarget cells) is held down; the mesh is made again, such edges given at least
/// half their targets, at most HeldDownRounds times.
constexpr double HeldDownShare = 0.25;
constexpr double HeldDownTarget = 4.0;
constexpr int HeldDownRounds = 3;

std::size_t TotalInvertedQuads(const SubmapMesh& mesh)
{
  return std::accumulate(mesh.faceInvertedQuads.begin(), mesh.faceInvertedQuads.end(), std::size_t{ 0 });
}

/// The smoother's work per pass over a face (SmoothInterior's units, a node's step each:
/// some 0.2 µs): the faces' own smoothing shares it by their nodes, and the second pass
/// around the quads still tangled has as much again. Without a bound a large tangled patch
/// took the fuzzer's inputs 6-17 s; the property test's faces use at most a tenth of theirs.
constexpr double SmoothingWorkPerPass = 2e6;

/// Smooths the quads from `firstQuad` on, moving the nodes `movable` (ascending ids) by at
/// most `work` node steps, and marks those whose nodes moved as smoothed. Returns how many
/// are still flat or inverted.
std::size_t SmoothQuads(SubmapMesh& mesh, std::size_t firstQuad, const std::vector<std::size_t>& movable,
  int iterations, double work)
{
  const std::vector<Quad> quads(mesh.quads.begin() + static_cast<std::ptrdiff_t>(firstQuad), mesh.quads.end());
  const std::vector<bool> moved =
    SmoothInterior(mesh.nodes, movable, quads, iterations, static_cast<std::size_t>(std::max(work, 1.0)));
  for (std::size_t q = 0; q < quads.size(); ++q)
  {
    for (std::size_t node : quads[q])
    {
      const auto at = std::lower_bound(movable.begin(), movable.end(), node);
      if (at != movable.end() && *at == node && moved[static_cast<std::size_t>(at - movable.begin())])
      {
        mesh.smoothed[firstQuad + q] = 1;
      }
    }
  }
  return FlatOrInvertedQuads(mesh.nodes, mesh.quads, firstQuad, mesh.quads.size());
}

/// The nodes within `rings` cells of an inverted quad, ascending, but those on the input
/// boundary and the topology's vertices (which stay where stages 1–3 put them).
std::vector<std::size_t> NodesNearInvertedQuads(const SubmapMesh& mesh, int rings)
{
  std::vector<std::vector<std::size_t>> quadsOf(mesh.nodes.size());
  std::vector<bool> near(mesh.nodes.size(), false);
  for (std::size_t q = 0; q < mesh.quads.size(); ++q)
  {
    const bool inverted = IsFlatOrInverted(mesh.nodes, mesh.quads[q]);
    for (std::size_t node : mesh.quads[q])
    {
      quadsOf[node].push_back(q);
      near[node] = near[node] || inverted;
    }
  }
  for (int ring = 0; ring < rings; ++ring)
  {
    std::vector<bool> grown = near;
    for (std::size_t node = 0; node < mesh.nodes.size(); ++node)
    {
      if (!near[node])
      {
        continue;
      }
      for (std::size_t q : quadsOf[node])
      {
        for (std::size_t other : mesh.quads[q])
        {
          grown[other] = true;
        }
      }
    }
    near = std::move(grown);
  }
  std::vector<std::size_t> movable;
  for (std::size_t node = mesh.vertexSource.size(); node < mesh.nodes.size(); ++node)
  {
    if (near[node] && !mesh.onBoundary[node])
    {
      movable.push_back(node);
    }
  }
  return movable;
}

} // namespace

std::vector<double> GradedPositions(double length, int count, double startSize, double endSize)
{
  std::vector<double> positions(static_cast<std::size_t>(count) + 1, 0.0);
  const double ratio =
    count > 1 ? std::pow(endSize / startSize, 1.0 / static_cast<double>(count - 1)) : 1.0;
  double step = std::fabs(ratio - 1.0) < 1e-12
    ? length / count
    : length * (ratio - 1.0) / (std::pow(ratio, count) - 1.0);
  for (int k = 1; k <= count; ++k)
  {
    positions[static_cast<std::size_t>(k)] = positions[static_cast<std::size_t>(k - 1)] + step;
    step *= ratio;
  }
  positions.back() = length;
  return positions;
}

namespace
{

/// A cut at a vertex of ThinReflexLargest to ReflexCutLargest where a face folded
/// (MeshSubmap): the nodes of its folded quads, and which of the points near them to cut
/// (CutReflexCandidate), if any.
struct FoldCut
{
  std::vector<Point2> tangled;
  std::optional<std::size_t> candidate;
};

/// What a FoldCut found: the candidates there were, and the eqn (5) factor of its cut
/// (nothing where it was not cut).
struct FoldCutMade
{
  std::size_t candidates = 0;
  std::optional<double> factor;
};

/// MeshSubmap with round faces that have a corner below RoundFaceSharpestCorner made O-grids
/// or left to PickCorners, as `sharpOnes` says; counts such faces in `sharpRoundFaces`.
SubmapMesh MeshSubmapWithRoundFaces(const std::vector<Point2>& points, const std::vector<bool>& vertexHint,
  const std::vector<std::vector<std::size_t>>& cycles, const SubmapOptions& options, const FoldCut& foldCut,
  FoldCutMade& foldCutMade, SharpRoundFaces sharpOnes, std::size_t& sharpRoundFaces, const EdgeDescriber& describe,
  const ItemNamer& faceName, const ItemNamer& pointName, const PlaceNamer& placeName,
  const ProgressCallback& progress)
{
  if (!(options.elementSize > 0.0) || !std::isfinite(options.elementSize))
  {
    throw InputError("the element size must be a positive number");
  }
  if (!(options.smoothingThreshold >= 0.0 && options.smoothingThreshold <= 1.0))
  {
    std::ostringstream s;
    s << "SmoothingThreshold must lie in [0, 1], got " << options.smoothingThreshold;
    throw InputError(s.str());
  }
  PhaseClock clock;
  if (options.verifyInput)
  {
    std::vector<std::vector<std::size_t>> loops = BoundaryLoops(points.size(), cycles, pointName);
    ReportProgress(progress, 0.005);
    // CheckPartition wants the outer loop first.
    std::stable_sort(loops.begin(), loops.end(),
      [&](const auto& a, const auto& b) { return TwiceArea(points, a) > TwiceArea(points, b); });
    if (std::count_if(loops.begin(), loops.end(), [&](const auto& loop) { return TwiceArea(points, loop) > 0.0; }) != 1)
    {
      throw InputError("the virtual faces do not partition a face: their boundary has " +
        std::to_string(loops.size()) + " loops, but not one outer (counter-clockwise) loop with holes");
    }
    const std::string problem = CheckPartition(
      points, loops, cycles, OverlapTest::WhereUnproven, PartOf(progress, 0.005, 0.01));
    if (!problem.empty())
    {
      throw InputError("the virtual faces do not partition a face (" + problem + ")");
    }
  }
  const double checkSeconds = clock.Lap();
  ReportProgress(progress, 0.01);
  PatchSplit split = SplitConcaveBends(
    points, vertexHint, cycles, options.bendTurn, 0.3 * options.elementSize);
  const DestroyedApartOnThrow<PatchSplit> splitOnAbort(split);
  MarkConvexBends(split, options.bendTurn);
  SplitReflexVertices(split, ReflexCutLargest, ReflexCutResolved, 0.3 * options.elementSize);
  if (foldCut.candidate)
  {
    foldCutMade.candidates = CutReflexCandidate(split, foldCut.tangled, FoldCutReach * options.elementSize,
      ThinReflexLargest, ReflexCutLargest, ReflexCutResolved, 0.3 * options.elementSize, *foldCut.candidate,
      foldCutMade.factor);
  }
  SplitAtKinks(split, KinkMildest, KinkSharpest, options.elementSize, 0.3 * options.elementSize);
  SplitThinReflexVertices(split, ThinReflexLargest, options.elementSize);
  SplitRightTriangles(split, RoundFaceCornerAngle, RightCornerTolerance,
    RightTriangleShortestLeg * options.elementSize, 0.3 * options.elementSize);
  ReportProgress(progress, 0.02);
  sharpRoundFaces = SplitRoundFaces(split, RoundFaceCornerAngle, RoundFaceSharpestCorner, sharpOnes);
  ReportProgress(progress, 0.025);
  SubmapTopology topology =
    BuildSubmapTopology(
      split.points, split.vertexHint, split.cycles, options.elementSize, PartOf(progress, 0.025, 0.035));
  const DestroyedApartOnThrow<SubmapTopology> topologyOnAbort(topology);
  ReportProgress(progress, 0.035);
  PickCorners(topology, {}, {}, PartOf(progress, 0.035, 0.04));
  ReportProgress(progress, 0.04);
  auto nameOfFace = [&](std::size_t f) { return NameOf(faceName, "virtual face", split.origin[f]); };
  const LoopProgress bothWaysProgress(progress, topology.faces.size(), 0.04, 0.05, EdgesPerReport);
  for (std::size_t f = 0; f < topology.faces.size(); ++f)
  {
    bothWaysProgress(f);
    std::vector<std::size_t> edges;
    for (const EdgeUse& use : topology.faces[f].uses)
    {
      edges.push_back(use.edge);
    }
    std::sort(edges.begin(), edges.end());
    if (std::adjacent_find(edges.begin(), edges.end()) != edges.end())
    {
      throw InputError(nameOfFace(f) +
        " walks an edge both ways (a bridge into a hole); the mesher needs virtual faces that "
        "are simple polygons: split the hole with split lines instead (SmoothHoleSplits)");
    }
  }
  ReportProgress(progress, 0.05);

  const std::size_t edgeCount = topology.edges.size();
  std::vector<EdgeDescription> described(edgeCount);
  const DestroyedApartOnThrow<std::vector<EdgeDescription>> describedOnAbort(described);
  const LoopProgress describeProgress(progress, 2 * edgeCount, 0.05, 0.07, EdgesPerReport);
  // Boundary edges first: a point the splits added on the boundary lies on a chord between
  // two of the caller's points, and moves to where its edges' curves end (on the input
  // boundary, for the filter) before the split lines to it are described.
  for (std::size_t k = 0; k < 2 * edgeCount; ++k)
  {
    describeProgress(k);
    const std::size_t e = k % edgeCount;
    const bool onBoundary = topology.edges[e].useCount == 1;
    if (onBoundary != (k < edgeCount))
    {
      continue;
    }
    const std::vector<std::size_t>& chain = topology.edges[e].points;
    if (describe)
    {
      std::vector<Point2> positions;
      for (std::size_t p : chain)
      {
        positions.push_back(topology.points[p]);
      }
      described[e] = describe(chain, positions, onBoundary);
      if (onBoundary)
      {
        for (const auto& [p, end] : { std::pair(chain.front(), described[e].curve.front()),
               std::pair(chain.back(), described[e].curve.back()) })
        {
          if (p >= points.size())
          {
            topology.points[p] = end;
          }
        }
      }
    }
    else
    {
      for (std::size_t p : chain)
      {
        described[e].curve.push_back(topology.points[p]);
      }
    }
    EdgeDescription& edge = described[e];
    for (double* size : { &edge.startSize, &edge.endSize })
    {
      if (!(*size > 0.0) || !std::isfinite(*size))
      {
        *size = options.elementSize;
      }
    }
  }
  // The caller names its own points; those the splits and the topology added, past them,
  // are named by their place.
  auto endName = [&](std::size_t p) {
    if (p < points.size())
    {
      return NameOf(pointName, "point", p);
    }
    return "a point stage 4 added at " + PlaceOf(placeName, topology.points[p]);
  };
  auto edgeName = [&](std::size_t e) {
    const std::vector<std::size_t>& chain = topology.edges[e].points;
    return "the edge from " + endName(chain.front()) + " to " + endName(chain.back());
  };

  const double topologySeconds = clock.Lap();
  const ItemNamer variableName = [&](std::size_t v) {
    if (v < edgeCount)
    {
      return edgeName(v) + (described[v].frozenGroup >= 0 ? " (frozen)" : "");
    }
    return std::string("a spoke of a polygon primitive");
  };
  ReportProgress(progress, 0.07);
  const ItemNamer splitFaceName = [&](std::size_t f) { return nameOfFace(f); };
  // Set once for every round below: maps that became primitives stay primitives, and
  // primitives that became maps stay maps.
  std::vector<bool> noMap(topology.faces.size(), false);
  std::vector<bool> mapOnly(topology.faces.size(), false);
  // The mesh at the given edge sizes: counts, nodes, fill and smoothing.
  const auto meshAtSizes = [&](const std::vector<EdgeDescription>& described, const std::vector<int>& fewest,
                              const ProgressCallback& progress) {
    // Maps whose opposite sides no integer counts make agree (a ring of maps around a split
    // bend, whose sides' edges close on themselves) become polygon primitives, whose spokes
    // give the counts room, until the counts exist or no map is left among the equalities
    // the error names (found as it names them): then that error is the face's. Counts the
    // user froze are not worked around: where a frozen edge is among those named, the error
    // is the user's to see.
    IntervalSetup setup;
    const DestroyedApartOnThrow<IntervalSetup> setupOnAbort(setup);
    IntervalSolution solution;
    while (true)
    {
      setup = SetUpIntervals(topology, described, fewest, PartOf(progress, 0.07, 0.07));
      std::vector<double> targets;
      for (const IntervalVariable& variable : setup.problem.variables)
      {
        targets.push_back(variable.target);
      }
      CheckNodeBudget(MeshNodeCount(topology, setup, targets, PartOf(progress, 0.07, 0.07)), options);
      ReportProgress(progress, 0.08);
      std::vector<std::size_t> named;
      bool frozenNamed = false;
      try
      {
        solution = SolveIntervals(setup.problem,
          [&](std::size_t v) {
            frozenNamed = frozenNamed || (v < edgeCount && described[v].frozenGroup >= 0);
            return variableName(v);
          },
          [&](std::size_t q) {
            named.push_back(q);
            return EqualityName(setup.equalityOrigins[q], splitFaceName);
          },
          PartOf(progress, 0.08, 0.2));
        break;
      }
      catch (const ComponentTooLargeForMilp& tooLarge)
      {
        // Its primitives of four vertices or more become maps, which leaves the counts a
        // network where the primitives were all that made them none.
        bool changed = false;
        for (std::size_t q : tooLarge.equalities)
        {
          const EqualityOrigin& origin = setup.equalityOrigins[q];
          if (origin.kind == EqualityOrigin::PrimitiveSide && !noMap[origin.item] && !mapOnly[origin.item] &&
            topology.faces[origin.item].uses.size() >= 4)
          {
            mapOnly[origin.item] = true;
            changed = true;
          }
        }
        if (!changed)
        {
          throw;
        }
        PickCorners(topology, noMap, mapOnly, PartOf(progress, 0.07, 0.07));
      }
      catch (const InputError&)
      {
        bool changed = false;
        for (std::size_t q : named)
        {
          const EqualityOrigin& origin = setup.equalityOrigins[q];
          if (!frozenNamed && origin.kind == EqualityOrigin::MapSides && !noMap[origin.item])
          {
            noMap[origin.item] = true;
            changed = true;
          }
        }
        if (!changed)
        {
          throw;
        }
        PickCorners(topology, noMap, mapOnly, PartOf(progress, 0.07, 0.07));
      }
    }
    const double nodeCount = MeshNodeCount(topology, setup, solution.counts, PartOf(progress, 0.2, 0.2));
    CheckNodeBudget(nodeCount, options);
    ReportProgress(progress, 0.2);

    SubmapMesh mesh;
    mesh.nodes.reserve(static_cast<std::size_t>(nodeCount));
    mesh.onBoundary.reserve(mesh.nodes.capacity());
    mesh.quads.reserve(
      static_cast<std::size_t>(MeshQuadCount(topology, setup, solution.counts, PartOf(progress, 0.2, 0.2))));
    mesh.componentCount = solution.componentCount;
    mesh.seconds.check = checkSeconds;
    mesh.seconds.topology = topologySeconds;
    mesh.seconds.assignment = clock.Lap();
    // Slots: one per vertex, then one per interior node of each edge; slots on one grid
    // line of a chain of maps are united.
    constexpr std::size_t NoSlot = static_cast<std::size_t>(-1);
    std::vector<std::size_t> vertexSlot(topology.points.size(), NoSlot);
    std::vector<std::size_t> vertexOfSlot;
    for (const TopologyEdge& edge : topology.edges)
    {
      for (std::size_t p : { edge.points.front(), edge.points.back() })
      {
        if (vertexSlot[p] == NoSlot)
        {
          vertexSlot[p] = vertexOfSlot.size();
          vertexOfSlot.push_back(p);
        }
      }
    }
    EdgeNodeIds slots(edgeCount);
    const DestroyedApartOnThrow<EdgeNodeIds> slotsOnAbort(slots);
    std::size_t slotCount = vertexOfSlot.size();
    // The slots, grid lines and nodes of a 10^6-vertex skyline take some 0.6 s: reports
    // (and abort checks) every few thousand edges and faces.
    const LoopProgress slotProgress(progress, edgeCount, 0.2, 0.22, EdgesPerReport);
    for (std::size_t e = 0; e < edgeCount; ++e)
    {
      slotProgress(e);
      const int count = solution.counts[e];
      std::vector<std::size_t>& ids = slots[e];
      ids.reserve(static_cast<std::size_t>(count) + 1);
      ids.push_back(vertexSlot[topology.edges[e].points.front()]);
      for (int k = 1; k < count; ++k)
      {
        ids.push_back(slotCount++);
      }
      ids.push_back(vertexSlot[topology.edges[e].points.back()]);
    }
    // Interior slots on one grid line are united; a vertex ends lines of both families, so
    // it is not united but attached to the lines it meets, as their anchor.
    DisjointSets gridLines(slotCount);
    std::vector<std::pair<std::size_t, std::size_t>> attached; // (interior slot, vertex point)
    const std::size_t vertexSlots = vertexOfSlot.size();
    const LoopProgress lineProgress(progress, topology.faces.size(), 0.22, 0.25, EdgesPerReport);
    for (std::size_t f = 0; f < topology.faces.size(); ++f)
    {
      lineProgress(f);
      const TopologyFace& face = topology.faces[f];
      if (face.type != PatchType::Map)
      {
        continue;
      }
      for (std::size_t j = 0; j < 2; ++j)
      {
        const std::vector<std::size_t> side = SideIds(slots, SideUses(face, j));
        const std::vector<std::size_t> opposite = SideIds(slots, SideUses(face, j + 2));
        for (std::size_t k = 0; k < side.size(); ++k)
        {
          const std::size_t a = side[k];
          const std::size_t b = opposite[opposite.size() - 1 - k];
          if (a >= vertexSlots && b >= vertexSlots)
          {
            gridLines.Join(a, b);
          }
          else if (a >= vertexSlots || b >= vertexSlots)
          {
            attached.emplace_back(std::max(a, b), vertexOfSlot[std::min(a, b)]);
          }
        }
      }
    }
    std::unordered_map<std::size_t, std::vector<std::size_t>> verticesOnLine;
    const DestroyedApartOnThrow<std::unordered_map<std::size_t, std::vector<std::size_t>>> linesOnAbort(verticesOnLine);
    const LoopProgress attachedChecks(progress, attached.size(), 0.25, 0.25, EdgesPerReport);
    for (std::size_t a = 0; a < attached.size(); ++a)
    {
      attachedChecks(a);
      const auto& [slot, vertex] = attached[a];
      std::vector<std::size_t>& vertices = verticesOnLine[gridLines.Find(slot)];
      if (std::find(vertices.begin(), vertices.end(), vertex) == vertices.end())
      {
        vertices.push_back(vertex);
      }
    }

    // Mesh nodes: the vertices, then each edge's interior nodes.
    for (std::size_t p : vertexOfSlot)
    {
      mesh.nodes.push_back(topology.points[p]);
      mesh.vertexSource.push_back(p < points.size() ? static_cast<long long>(p) : -1);
      mesh.onBoundary.push_back(0);
    }
    EdgeNodeIds edgeNodes(edgeCount);
    const DestroyedApartOnThrow<EdgeNodeIds> edgeNodesOnAbort(edgeNodes);
    std::vector<bool> anchored(edgeCount, false);
    const LoopProgress placeProgress(progress, edgeCount, 0.25, 0.3, EdgesPerReport);
    for (std::size_t e = 0; e < edgeCount; ++e)
    {
      placeProgress(e);
      const Curve curve(described[e].curve);
      const int count = solution.counts[e];
      std::vector<std::pair<int, double>> anchors;
      std::vector<double> projections; // of the vertices on one node's grid line
      for (int k = 1; k < count; ++k)
      {
        const auto line = verticesOnLine.find(gridLines.Find(slots[e][static_cast<std::size_t>(k)]));
        if (line == verticesOnLine.end())
        {
          continue;
        }
        // Vertices that agree (within a quarter cell) anchor the node at their mean; those
        // that do not are separate candidates, of which PlaceNodes keeps the consistent.
        projections.clear();
        for (std::size_t p : line->second)
        {
          projections.push_back(curve.Project(topology.points[p]));
        }
        const auto [low, high] = std::minmax_element(projections.begin(), projections.end());
        if (*high - *low <= 0.25 * curve.Length() / count)
        {
          anchors.emplace_back(k, std::accumulate(projections.begin(), projections.end(), 0.0) /
              static_cast<double>(projections.size()));
          continue;
        }
        for (double s : projections)
        {
          anchors.emplace_back(k, s);
        }
      }
      anchored[e] = !anchors.empty();
      const std::vector<double> positions = PlaceNodes(curve, count, described[e], anchors);
      const bool boundary = topology.edges[e].useCount == 1;
      std::vector<std::size_t>& ids = edgeNodes[e];
      ids.reserve(static_cast<std::size_t>(count) + 1);
      ids.push_back(slots[e].front());
      for (int k = 1; k < count; ++k)
      {
        ids.push_back(mesh.nodes.size());
        mesh.nodes.push_back(curve.Evaluate(positions[static_cast<std::size_t>(k)]));
        mesh.onBoundary.push_back(boundary ? 1 : 0);
      }
      ids.push_back(slots[e].back());
      if (boundary)
      {
        mesh.onBoundary[ids.front()] = 1;
        mesh.onBoundary[ids.back()] = 1;
      }
      mesh.edges.push_back({ ids.front(), ids.back(), curve.Length(), setup.problem.variables[e].target, count });
    }
    StraightenAcrossParallelSides(topology, solution.counts, described, anchored, edgeNodes, mesh.nodes);
    mesh.seconds.placement = clock.Lap();
    ReportProgress(progress, 0.3);

    for (std::size_t f = 0; f < topology.faces.size(); ++f)
    {
      const TopologyFace& face = topology.faces[f];
      const std::size_t firstNode = mesh.nodes.size();
      const std::size_t firstQuad = mesh.quads.size();
      const std::size_t k = face.corners.size();
      std::vector<std::vector<std::size_t>> sides(k);
      for (std::size_t j = 0; j < k; ++j)
      {
        sides[j] = SideIds(edgeNodes, SideUses(face, j));
      }
      const double faceStart = 0.3 + 0.7 * static_cast<double>(f) / static_cast<double>(topology.faces.size());
      const ProgressCallback rowProgress =
        PartOf(progress, faceStart, faceStart + 0.7 / static_cast<double>(topology.faces.size()));
      // 0 smooths only inverted cells: cells at or below it.
      bool poor = false;
      if (face.type == PatchType::Map)
      {
        poor = FillPatch({ sides[0], sides[1], sides[2], sides[3] }, mesh.nodes, mesh.quads,
          options.smoothingThreshold, rowProgress).anyBelow;
      }
      else
      {
        // Spoke j runs from the node that cuts side j (after s_(j-1) cells) to the centre.
        std::vector<int> spoke(k);
        std::vector<std::size_t> cut(k);
        Point2 centre;
        for (std::size_t j = 0; j < k; ++j)
        {
          spoke[j] = solution.counts[setup.firstSpoke[f] + j];
        }
        for (std::size_t j = 0; j < k; ++j)
        {
          cut[j] = sides[j][static_cast<std::size_t>(spoke[(j + k - 1) % k])];
          centre = centre + mesh.nodes[cut[j]];
        }
        centre = (1.0 / static_cast<double>(k)) * centre;
        if (k == 3)
        {
          centre = TriangleCentre(
            { mesh.nodes[sides[0].front()], mesh.nodes[sides[1].front()], mesh.nodes[sides[2].front()] },
            { mesh.nodes[cut[0]], mesh.nodes[cut[1]], mesh.nodes[cut[2]] }, { spoke[0], spoke[1], spoke[2] });
        }
        const std::size_t centreNode = mesh.nodes.size();
        mesh.nodes.push_back(centre);
        std::vector<std::vector<std::size_t>> spokes(k);
        for (std::size_t j = 0; j < k; ++j)
        {
          const Point2 from = mesh.nodes[cut[j]];
          const Point2 to = mesh.nodes[centreNode];
          spokes[j].push_back(cut[j]);
          for (int i = 1; i < spoke[j]; ++i)
          {
            spokes[j].push_back(mesh.nodes.size());
            mesh.nodes.push_back(from + (static_cast<double>(i) / spoke[j]) * (to - from));
          }
          spokes[j].push_back(centreNode);
        }
        for (std::size_t j = 0; j < k; ++j)
        {
          const std::vector<std::size_t>& before = sides[(j + k - 1) % k];
          const std::size_t cutBefore = static_cast<std::size_t>(spoke[(j + k - 2) % k]);
          const std::vector<std::size_t>& after = sides[j];
          const std::size_t cutAfter = static_cast<std::size_t>(spoke[(j + k - 1) % k]);
          const std::vector<std::size_t>& back = spokes[(j + k - 1) % k];
          poor = FillPatch({ std::vector<std::size_t>(before.begin() + static_cast<std::ptrdiff_t>(cutBefore), before.end()),
                             std::vector<std::size_t>(after.begin(), after.begin() + static_cast<std::ptrdiff_t>(cutAfter) + 1),
                             spokes[j], std::vector<std::size_t>(back.rbegin(), back.rend()) },
                   mesh.nodes, mesh.quads, options.smoothingThreshold).anyBelow || poor;
        }
      }
      mesh.onBoundary.resize(mesh.nodes.size(), 0);
      mesh.faceQuadEnd.push_back(mesh.quads.size());
      mesh.faceOrigin.push_back(split.origin[f]);
      mesh.smoothed.resize(mesh.quads.size(), 0);
      mesh.faceInvertedQuads.push_back(0);
      if (poor)
      {
        std::vector<std::size_t> movable(mesh.nodes.size() - firstNode);
        std::iota(movable.begin(), movable.end(), firstNode);
        mesh.faceInvertedQuads.back() = SmoothQuads(mesh, firstQuad, movable, options.smoothingIterations,
          SmoothingWorkPerPass * static_cast<double>(movable.size()) / std::max(nodeCount, 1.0));
      }
      mesh.faceTypes.push_back(face.type);
      ReportProgress(progress, 0.3 + 0.7 * static_cast<double>(f + 1) / static_cast<double>(topology.faces.size()));
    }
    // A face's own smoothing moves only its interior nodes, so a cell pinned by the nodes of
    // a split line (a fan towards a short side, a sliver at a concave fillet) may stay
    // tangled: then the nodes around it move, those inside split lines included.
    if (TotalInvertedQuads(mesh) > 0)
    {
      SmoothQuads(
        mesh, 0, NodesNearInvertedQuads(mesh, TangleRings), options.smoothingIterations, SmoothingWorkPerPass);
      for (std::size_t f = 0; f < mesh.faceQuadEnd.size(); ++f)
      {
        const std::size_t first = f == 0 ? 0 : mesh.faceQuadEnd[f - 1];
        mesh.faceInvertedQuads[f] = FlatOrInvertedQuads(mesh.nodes, mesh.quads, first, mesh.faceQuadEnd[f]);
      }
    }
    mesh.seconds.fill = clock.Lap();
    return mesh;
  };
  SubmapMesh mesh = meshAtSizes(described, {}, progress);
  // A second making reads the abort flag as the first did, with the bar left at its end.
  const ProgressCallback heldAtEnd = progress ? ProgressCallback([&](double) { return progress(1.0); }) : ProgressCallback{};
  // The cheapest counts of a chain of maps whose sides hold short edges (a hole's arcs
  // between its split points) keep long edges far below their targets: a plate's corner
  // face 90 x 83 beside a bolt circle got 10 quads at ElementSize 2. Such edges get at least
  // half their targets, and the mesh is made again while that leaves no more tangled quads
  // and bounds the counts can meet.
  std::vector<int> fewest(described.size(), 1);
  for (int round = 0; round < HeldDownRounds; ++round)
  {
    std::vector<int> raised = fewest;
    for (std::size_t e = 0; e < described.size(); ++e)
    {
      const SubmapEdgeCount& edge = mesh.edges[e];
      if (described[e].frozenGroup < 0 && edge.target >= HeldDownTarget && edge.count < HeldDownShare * edge.target)
      {
        raised[e] = std::max(raised[e], static_cast<int>(std::floor(0.5 * edge.target)));
      }
    }
    if (raised == fewest)
    {
      break;
    }
    try
    {
      SubmapMesh candidate = meshAtSizes(described, raised, heldAtEnd);
      if (TotalInvertedQuads(candidate) > TotalInvertedQuads(mesh))
      {
        break;
      }
      mesh = std::move(candidate);
      fewest = std::move(raised);
    }
    catch (const InputError&)
    {
      break; // past the node budget, or bounds no counts meet: the mesh stands
    }
  }
  // Quads the smoother leaves tangled are most often in faces too thin for their cells: a
  // map one cell across between two arcs, every node on the boundary, where nothing may
  // move. The edges' sizes of the tangled faces and of the faces beside them (whose nodes
  // on the split lines pin the tangle) are halved, those their counts chain to follow, and
  // the mesh is made again while that leaves fewer such quads (on the property test's 10^5
  // faces: 117 with an inverted quad, 79 with the tangled faces alone, 68 with their
  // neighbours, 65 with the whole face halved). Halved sizes alone leave the counts where
  // the chain of maps holds them: a strip of one cell across a length of 5 sizes stayed one
  // cell (arcs:1:0:8105), since the cheapest counts of a chain whose sides hold short edges
  // keep long edges far below their targets. So a tangled face's edges also get at least
  // half their targets at the new sizes.
  // A fold cut's making is judged at the face's sizes: halved, each candidate that does not
  // mend would cost as much as the face's first making.
  const int refiningRounds = foldCut.candidate ? 0 : RefiningRounds;
  for (int round = 0; round < refiningRounds && TotalInvertedQuads(mesh) > 0; ++round)
  {
    std::vector<bool> ofTangledFace(described.size(), false);
    for (std::size_t f = 0; f < mesh.faceInvertedQuads.size(); ++f)
    {
      if (mesh.faceInvertedQuads[f] > 0)
      {
        for (const EdgeUse& use : topology.faces[f].uses)
        {
          ofTangledFace[use.edge] = true;
        }
      }
    }
    std::vector<EdgeDescription> refined = described;
    for (const TopologyFace& face : topology.faces)
    {
      const auto& uses = face.uses;
      if (std::any_of(uses.begin(), uses.end(), [&](const EdgeUse& use) { return ofTangledFace[use.edge]; }))
      {
        for (const EdgeUse& use : uses)
        {
          refined[use.edge].startSize = 0.5 * described[use.edge].startSize;
          refined[use.edge].endSize = 0.5 * described[use.edge].endSize;
        }
      }
    }
    std::vector<int> fewestRefined = fewest;
    for (std::size_t e = 0; e < refined.size(); ++e)
    {
      if (ofTangledFace[e] && refined[e].frozenGroup < 0)
      {
        const EdgeDescription& edge = refined[e];
        const double target = TargetCount(PolylineLength(edge.curve), edge.startSize, edge.endSize);
        fewestRefined[e] = std::max(fewestRefined[e], static_cast<int>(std::floor(0.5 * target)));
      }
    }
    // Halved sizes alone first, as before the bounds (which left a fuzzer's spike with a flat
    // quad that halving alone mends); with the bounds too where that leaves no fewer tangled
    // quads (a second making on every round doubled the time of large tangled faces).
    std::optional<SubmapMesh> finer;
    std::vector<int> finerFewest;
    for (const std::vector<int>* bounds : { &fewest, &fewestRefined })
    {
      if ((finer && TotalInvertedQuads(*finer) < TotalInvertedQuads(mesh)) ||
        (bounds != &fewest && fewestRefined == fewest))
      {
        break;
      }
      try
      {
        SubmapMesh candidate = meshAtSizes(refined, *bounds, heldAtEnd);
        if (!finer || TotalInvertedQuads(candidate) < TotalInvertedQuads(*finer))
        {
          finer = std::move(candidate);
          finerFewest = *bounds;
        }
      }
      catch (const InputError&)
      {
        // Past the node budget, say, or bounds no counts meet: not this candidate.
      }
    }
    if (!finer || TotalInvertedQuads(*finer) >= TotalInvertedQuads(mesh))
    {
      break; // the coarser mesh stands, with its warning
    }
    mesh = std::move(*finer);
    described = std::move(refined);
    fewest = std::move(finerFewest);
  }
  return mesh;
}

/// MeshSubmapWithRoundFaces, its round faces judged by the mesh: O-grids first, and where
/// quads stay tangled, again with the sharp ones primitives.
SubmapMesh MeshSubmapJudgingRoundFaces(const std::vector<Point2>& points, const std::vector<bool>& vertexHint,
  const std::vector<std::vector<std::size_t>>& cycles, const SubmapOptions& options, const FoldCut& foldCut,
  FoldCutMade& foldCutMade, const EdgeDescriber& describe, const ItemNamer& faceName, const ItemNamer& pointName,
  const PlaceNamer& placeName, const ProgressCallback& progress)
{
  std::size_t sharpRoundFaces = 0;
  SubmapMesh mesh = MeshSubmapWithRoundFaces(points, vertexHint, cycles, options, foldCut, foldCutMade,
    SharpRoundFaces::Split, sharpRoundFaces, describe, faceName, pointName, placeName, progress);
  if (TotalInvertedQuads(mesh) == 0 || sharpRoundFaces == 0)
  {
    return mesh;
  }
  // A thin triangle with a blunt third corner has two corners below RoundFaceCornerAngle, as
  // an oval has: its O-grid's maps folded at the tips of a star's sliver (star:1:0:3767 of
  // the property test), where a triangle primitive does not, but a triangle primitive
  // folded where its O-grid did not (the fuzzer's thin_triangle_inverted_quad). Where
  // quads stay tangled, the face is meshed again with such faces primitives, and the mesh
  // with fewer tangled quads is kept (other faces, without such a face, are meshed once).
  SubmapOptions checked = options;
  checked.verifyInput = false; // the first making checked the partition
  const ProgressCallback heldAtEnd =
    progress ? ProgressCallback([&](double) { return progress(1.0); }) : ProgressCallback{};
  try
  {
    SubmapMesh sharpNotRound = MeshSubmapWithRoundFaces(points, vertexHint, cycles, checked, foldCut, foldCutMade,
      SharpRoundFaces::Left, sharpRoundFaces, describe, faceName, pointName, placeName, heldAtEnd);
    return TotalInvertedQuads(sharpNotRound) < TotalInvertedQuads(mesh) ? sharpNotRound : mesh;
  }
  catch (const InputError&)
  {
    return mesh; // no counts for the primitives, say: the O-grids stand, with their warning
  }
}

} // namespace

SubmapMesh MeshSubmap(const std::vector<Point2>& points, const std::vector<bool>& vertexHint,
  const std::vector<std::vector<std::size_t>>& cycles, const SubmapOptions& options,
  const EdgeDescriber& describe, const ItemNamer& faceName, const ItemNamer& pointName,
  const PlaceNamer& placeName, const ProgressCallback& progress)
{
  FoldCut foldCut;
  FoldCutMade foldCutMade;
  SubmapMesh mesh = MeshSubmapJudgingRoundFaces(
    points, vertexHint, cycles, options, foldCut, foldCutMade, describe, faceName, pointName, placeName, progress);
  if (TotalInvertedQuads(mesh) == 0)
  {
    return mesh;
  }
  // Vertices of ThinReflexLargest to ReflexCutLargest that no split takes (where split lines
  // meet the facets of holes and fillets; cut at every face, they made faces fold that mesh
  // cleanly without) can fold the map or primitive whose side they are (a thin dart of
  // 197 degrees, a 12-gon hole's 210-degree corners). So where quads stay tangled, each such
  // point near them (vertex or not), the nearest first, is cut in turn as SplitReflexVertices
  // would, the face meshed again, and the cut whose mesh has the fewest tangled quads (then
  // the best by eqn 5) kept where that is fewer. Faces meshed cleanly are meshed once.
  for (const Quad& quad : mesh.quads)
  {
    if (IsFlatOrInverted(mesh.nodes, quad))
    {
      for (const auto node : quad)
      {
        foldCut.tangled.push_back(mesh.nodes[node]);
      }
    }
  }
  SubmapOptions checked = options;
  checked.verifyInput = false; // the first making checked the partition
  const ProgressCallback heldAtEnd =
    progress ? ProgressCallback([&](double) { return progress(1.0); }) : ProgressCallback{};
  std::optional<SubmapMesh> best;
  double bestFactor = 0.0;
  // The first making counts the candidates.
  for (std::size_t candidate = 0, count = 1; candidate < std::min(count, FoldCutCandidates); ++candidate)
  {
    foldCut.candidate = candidate;
    try
    {
      SubmapMesh cut = MeshSubmapJudgingRoundFaces(
        points, vertexHint, cycles, checked, foldCut, foldCutMade, describe, faceName, pointName, placeName, heldAtEnd);
      if (foldCutMade.factor &&
        (!best || TotalInvertedQuads(cut) < TotalInvertedQuads(*best) ||
          (TotalInvertedQuads(cut) == TotalInvertedQuads(*best) && *foldCutMade.factor < bestFactor)))
      {
        best = std::move(cut);
        bestFactor = *foldCutMade.factor;
      }
    }
    catch (const InputError&)
    {
      // No counts for the faces so cut, say: not this candidate.
    }
    count = foldCutMade.candidates;
  }
  if (best && TotalInvertedQuads(*best) < TotalInvertedQuads(mesh))
  {
    return std::move(*best);
  }
  return mesh; // with its warning
}

} // namespace ags
