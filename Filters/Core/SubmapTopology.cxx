// SPDX-License-Identifier: GPL-3.0-or-later
#include "SubmapTopology.h"

#include "InputError.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>
#include <utility>

namespace ags
{
namespace
{

/// The directed segments of the cycles, grouped by start point and by end point (each
/// point has a few): matches the two uses of an edge by their first segments and counts a
/// point's neighbours, without a hash table or a vector per point.
class SegmentIndex
{
public:
  SegmentIndex(std::size_t pointCount, const std::vector<std::vector<std::size_t>>& cycles)
    : Outgoing(pointCount, cycles, false)
    , Incoming(pointCount, cycles, true)
    , Uses(Outgoing.Size(), EdgeUse{ NoEdge, true })
  {
  }

  /// The use recorded for the segment from a to b, if one was.
  const EdgeUse* Find(std::size_t a, std::size_t b) const
  {
    const std::size_t slot = this->Outgoing.Slot(a, b);
    return slot != NoSlot && this->Uses[slot].edge != NoEdge ? &this->Uses[slot] : nullptr;
  }

  /// Records the use that starts with the segment from a to b; nothing where no cycle
  /// walks that segment (the far side of a boundary edge): no cycle will look it up.
  void Add(std::size_t a, std::size_t b, EdgeUse use)
  {
    const std::size_t slot = this->Outgoing.Slot(a, b);
    if (slot != NoSlot)
    {
      this->Uses[slot] = use;
    }
  }

  /// How many points segments join to p, either way, each counted once.
  std::size_t DistinctNeighbours(std::size_t p) const
  {
    std::size_t count = 0;
    for (const Adjacency* side : { &this->Outgoing, &this->Incoming })
    {
      for (std::size_t k = side->First[p]; k < side->First[p + 1]; ++k)
      {
        const std::size_t q = side->Other[k];
        const bool seenBefore = side->Contains(p, q, k) ||
          (side == &this->Incoming && this->Outgoing.Contains(p, q, this->Outgoing.First[p + 1]));
        count += !seenBefore;
      }
    }
    return count;
  }

private:
  static constexpr std::size_t NoSlot = static_cast<std::size_t>(-1);
  static constexpr std::size_t NoEdge = static_cast<std::size_t>(-1);

  /// Per point, the other ends of the segments that start (or end) there.
  struct Adjacency
  {
    Adjacency(std::size_t pointCount, const std::vector<std::vector<std::size_t>>& cycles, bool ending)
      : First(pointCount + 1, 0)
    {
      for (const std::vector<std::size_t>& cycle : cycles)
      {
        for (std::size_t p : cycle)
        {
          ++this->First[p + 1];
        }
      }
      std::partial_sum(this->First.begin(), this->First.end(), this->First.begin());
      this->Other.resize(this->First.back());
      std::vector<std::size_t> filled(this->First.begin(), this->First.end() - 1);
      for (const std::vector<std::size_t>& cycle : cycles)
      {
        for (std::size_t k = 0; k < cycle.size(); ++k)
        {
          std::size_t from = cycle[k];
          std::size_t to = cycle[(k + 1) % cycle.size()];
          if (ending)
          {
            std::swap(from, to);
          }
          this->Other[filled[from]++] = to;
        }
      }
    }
    std::size_t Size() const { return this->Other.size(); }
    std::size_t Slot(std::size_t p, std::size_t q) const
    {
      for (std::size_t k = this->First[p]; k < this->First[p + 1]; ++k)
      {
        if (this->Other[k] == q)
        {
          return k;
        }
      }
      return NoSlot;
    }
    /// Whether q is among p's slots before `end`.
    bool Contains(std::size_t p, std::size_t q, std::size_t end) const
    {
      for (std::size_t k = this->First[p]; k < end; ++k)
      {
        if (this->Other[k] == q)
        {
          return true;
        }
      }
      return false;
    }

    std::vector<std::size_t> First; ///< per point, its first slot; then the slot count
    std::vector<std::size_t> Other; ///< per slot, the segment's other end
  };

  Adjacency Outgoing;
  Adjacency Incoming;
  std::vector<EdgeUse> Uses; ///< per outgoing slot, the use starting with it (NoEdge: none yet)
};

double ChainLength(const std::vector<Point2>& points, const std::vector<std::size_t>& chain)
{
  double length = 0.0;
  for (std::size_t k = 1; k < chain.size(); ++k)
  {
    length += Length(points[chain[k]] - points[chain[k - 1]]);
  }
  return length;
}

/// Rotates `cycle` to start at a vertex, and cuts it into edge uses.
std::vector<EdgeUse> CutIntoUses(SubmapTopology& topology, SegmentIndex& index,
  const std::vector<std::size_t>& cycle, std::size_t cycleIndex)
{
  const std::size_t n = cycle.size();
  std::size_t start = 0;
  while (start < n && !topology.isVertex[cycle[start]])
  {
    ++start;
  }
  std::vector<EdgeUse> uses;
  std::size_t k = 0;
  while (k < n)
  {
    std::vector<std::size_t> chain{ cycle[(start + k) % n] };
    do
    {
      ++k;
      chain.push_back(cycle[(start + k) % n]);
    } while (!topology.isVertex[chain.back()]);
    if (const EdgeUse* known = index.Find(chain[0], chain[1]))
    {
      ++topology.edges[known->edge].useCount;
      uses.push_back(*known);
      continue;
    }
    const std::size_t edge = topology.edges.size();
    const std::size_t last = chain.size() - 1;
    index.Add(chain[0], chain[1], { edge, true });
    index.Add(chain[last], chain[last - 1], { edge, false });
    TopologyEdge created;
    created.length = ChainLength(topology.points, chain);
    created.points = std::move(chain);
    created.useCount = 1;
    if (created.length <= 0.0)
    {
      throw InputError("virtual face " + std::to_string(cycleIndex) +
        " has an edge of zero length at point " + std::to_string(created.points[0]));
    }
    topology.edges.push_back(std::move(created));
    uses.push_back({ edge, true });
  }
  return uses;
}

Point2 Direction(const SubmapTopology& topology, std::size_t from, std::size_t to)
{
  return topology.points[to] - topology.points[from];
}

/// The point `steps` along the use from its start (0: its start vertex).
std::size_t PointAlong(const SubmapTopology& topology, const EdgeUse& use, std::size_t steps)
{
  const std::vector<std::size_t>& chain = topology.edges[use.edge].points;
  return use.forward ? chain[steps] : chain[chain.size() - 1 - steps];
}

/// The first point of the use at least `distance` from its start along it, but not past
/// half its length (the vertex at its other end measures its own angle there).
std::size_t PointAtDistance(const SubmapTopology& topology, const EdgeUse& use, double distance)
{
  const std::vector<std::size_t>& chain = topology.edges[use.edge].points;
  const double reach = std::min(distance, 0.5 * topology.edges[use.edge].length);
  double walked = 0.0;
  std::size_t steps = 1;
  for (; steps + 1 < chain.size(); ++steps)
  {
    walked += Length(Direction(topology, PointAlong(topology, use, steps - 1), PointAlong(topology, use, steps)));
    if (walked >= reach)
    {
      break;
    }
  }
  return PointAlong(topology, use, steps);
}

/// Degrees off 180 within which the boundary runs straight through a vertex.
constexpr double StraightThrough = 1e-6;

/// A chain is straight where no point lies farther than this, relative to the longest edge,
/// from the segment between its ends.
constexpr double StraightChainTolerance = 1e-6;

void ComputeAngles(const SubmapTopology& topology, TopologyFace& face, double angleScale)
{
  const std::size_t m = face.uses.size();
  face.angles.assign(m, 180.0);
  for (std::size_t i = 0; i < m; ++i)
  {
    const EdgeUse& in = face.uses[(i + m - 1) % m];
    const EdgeUse back{ in.edge, !in.forward };
    const std::size_t vertex = PointAlong(topology, face.uses[i], 0);
    // Where the boundary runs straight through the vertex (a pair vertex on a segment),
    // a bend further along that the mesh's scale sees may lie past the first node: a corner
    // there made its quad flat (its nodes on the straight piece, star:0:1:56702).
    const double straight = CounterClockwiseAngle(
      Direction(topology, vertex, PointAlong(topology, face.uses[i], 1)),
      Direction(topology, vertex, PointAlong(topology, back, 1)));
    if (std::fabs(straight - 180.0) <= StraightThrough)
    {
      continue;
    }
    face.angles[i] = CounterClockwiseAngle(
      Direction(topology, vertex, PointAtDistance(topology, face.uses[i], angleScale)),
      Direction(topology, vertex, PointAtDistance(topology, back, angleScale)));
  }
}

/// Splits edge `e` at chain position `at` (a point of the chain, made a vertex), in the
/// edge list and in every face that uses it.
void SplitEdge(SubmapTopology& topology, std::size_t e, std::size_t at)
{
  TopologyEdge& edge = topology.edges[e];
  TopologyEdge second;
  second.points.assign(edge.points.begin() + static_cast<std::ptrdiff_t>(at), edge.points.end());
  edge.points.resize(at + 1);
  edge.length = ChainLength(topology.points, edge.points);
  second.length = ChainLength(topology.points, second.points);
  second.useCount = edge.useCount;
  topology.isVertex[second.points[0]] = true;
  const std::size_t added = topology.edges.size();
  topology.edges.push_back(std::move(second));
  for (TopologyFace& face : topology.faces)
  {
    for (std::size_t i = 0; i < face.uses.size(); ++i)
    {
      if (face.uses[i].edge != e)
      {
        continue;
      }
      const bool forward = face.uses[i].forward;
      const EdgeUse first{ forward ? e : added, forward };
      const EdgeUse then{ forward ? added : e, forward };
      face.uses[i] = first;
      face.uses.insert(face.uses.begin() + static_cast<std::ptrdiff_t>(i) + 1, then);
      ++i;
    }
  }
}

/// Makes the chain point of edge `e` nearest half its length a vertex (a new point where
/// the edge is a single segment).
void SplitAtMiddle(SubmapTopology& topology, std::size_t e)
{
  TopologyEdge& edge = topology.edges[e];
  if (edge.points.size() == 2)
  {
    const Point2 middle = 0.5 * (topology.points[edge.points[0]] + topology.points[edge.points[1]]);
    topology.points.push_back(middle);
    topology.isVertex.push_back(true);
    edge.points.insert(edge.points.begin() + 1, topology.points.size() - 1);
  }
  double walked = 0.0;
  std::size_t at = 1;
  double best = edge.length;
  for (std::size_t k = 1; k + 1 < edge.points.size(); ++k)
  {
    walked += Length(topology.points[edge.points[k]] - topology.points[edge.points[k - 1]]);
    if (std::fabs(walked - 0.5 * edge.length) < best)
    {
      best = std::fabs(walked - 0.5 * edge.length);
      at = k;
    }
  }
  SplitEdge(topology, e, at);
}

/// The longest of the edges.
std::size_t LongestEdge(const SubmapTopology& topology, const std::vector<std::size_t>& edges)
{
  return *std::max_element(edges.begin(), edges.end(),
    [&](std::size_t a, std::size_t b) { return topology.edges[a].length < topology.edges[b].length; });
}

/// The distance of `p` from the segment from `a` to `b`.
double DistanceFromSegment(Point2 p, Point2 a, Point2 b)
{
  const Point2 ab = b - a;
  const double squared = Dot(ab, ab);
  const double t = squared > 0.0 ? std::clamp(Dot(p - a, ab) / squared, 0.0, 1.0) : 0.0;
  return Length(p - (a + t * ab));
}

/// Gives a face with fewer than three vertices one more: at the chain point farthest from
/// the segment between its edge's ends, where the boundary bends away from it (a sliver
/// with two sharp corners gets its third at its blunt bend; the middle of a straight edge
/// made a corner of 180 degrees and its quads folded), else at the middle of the longest edge.
void AddVertex(SubmapTopology& topology, TopologyFace& face)
{
  std::vector<std::size_t> edges;
  double farthest = 0.0;
  std::size_t bentEdge = 0;
  std::size_t bend = 0;
  for (const EdgeUse& use : face.uses)
  {
    edges.push_back(use.edge);
    const std::vector<std::size_t>& chain = topology.edges[use.edge].points;
    for (std::size_t k = 1; k + 1 < chain.size(); ++k)
    {
      const double distance = DistanceFromSegment(
        topology.points[chain[k]], topology.points[chain.front()], topology.points[chain.back()]);
      if (distance > farthest)
      {
        farthest = distance;
        bentEdge = use.edge;
        bend = k;
      }
    }
  }
  const std::size_t longest = LongestEdge(topology, edges);
  if (farthest > StraightChainTolerance * topology.edges[longest].length)
  {
    SplitEdge(topology, bentEdge, bend);
  }
  else
  {
    SplitAtMiddle(topology, longest);
  }
}

/// Gives every loop of the face's boundary (edges used once) with fewer than three edges
/// one more vertex, at the middle of its longest edge: a hole smaller than the element size
/// that two virtual faces share, one edge each, would otherwise be one interval a side,
/// both sides the same chord, and the quads would close over it.
void SplitLoopsOfTwoEdges(SubmapTopology& topology)
{
  // Each boundary edge's successor: the boundary edge whose use starts where its use ends.
  std::vector<std::size_t> startsAt(topology.points.size(), topology.edges.size());
  std::vector<std::pair<std::size_t, std::size_t>> boundary; // (edge, end point), as used
  for (const TopologyFace& face : topology.faces)
  {
    for (const EdgeUse& use : face.uses)
    {
      if (topology.edges[use.edge].useCount == 1)
      {
        const std::vector<std::size_t>& chain = topology.edges[use.edge].points;
        startsAt[use.forward ? chain.front() : chain.back()] = boundary.size();
        boundary.emplace_back(use.edge, use.forward ? chain.back() : chain.front());
      }
    }
  }
  std::vector<bool> walked(boundary.size(), false);
  std::vector<std::size_t> shortLoops; // the longest edge of each
  for (std::size_t first = 0; first < boundary.size(); ++first)
  {
    std::vector<std::size_t> loop;
    for (std::size_t b = first; b < boundary.size() && !walked[b]; b = startsAt[boundary[b].second])
    {
      walked[b] = true;
      loop.push_back(boundary[b].first);
    }
    if (!loop.empty() && loop.size() < 3)
    {
      shortLoops.push_back(LongestEdge(topology, loop));
    }
  }
  for (std::size_t e : shortLoops)
  {
    SplitAtMiddle(topology, e);
  }
}

/// What an irregular node (a primitive's centre) costs beside cell angles: a map wins
/// unless the primitive's angles are clearly better.
constexpr double IrregularNodePenalty = 0.5;

/// The vertices among which a map's corners are searched, by their gains (all four-subsets
/// of them are tried).
constexpr std::size_t MostMapCornerCandidates = 16;

/// What a map pays for opposite sides of unequal lengths, per squared log of their ratio:
/// with equal counts on both, a side much shorter than its opposite fans the grid towards
/// it (a side a fillet long against one of many elements), which the angles do not see.
constexpr double SideRatioPenalty = 0.25;
/// The corners the angles pick are searched again, with their sides' ratios, only where
/// opposite sides differ by more than this: a trapezoid keeps them (and the counts of a
/// chain of maps stay a network: a map cornered otherwise in a skyline's chain made its
/// interval problem GLPK's, 0.03 -> 11 s at 10^4 vertices).
constexpr double FanningSideRatio = 2.0;

/// The four corners (positions in face.uses, ascending, among `candidates`: at least four,
/// by decreasing gain) of the cheapest map, and what it costs beside all vertices being
/// side vertices: the corners' gains given up and its opposite sides' length ratios.
std::pair<double, std::vector<std::size_t>> CheapestMapCorners(const SubmapTopology& topology,
  const TopologyFace& face, const std::vector<double>& gain, std::vector<std::size_t> candidates)
{
  // Arclength from the face's first use to the start of each use.
  std::vector<double> at(face.uses.size() + 1, 0.0);
  for (std::size_t i = 0; i < face.uses.size(); ++i)
  {
    at[i + 1] = at[i] + topology.edges[face.uses[i].edge].length;
  }
  auto logRatio = [](double a, double b) { return a > 0.0 && b > 0.0 ? std::fabs(std::log(a / b)) : 50.0; };
  // The corners' gains given up, and the log ratios of their opposite sides.
  struct MapCost
  {
    double lost;
    double ratio02;
    double ratio13;
  };
  auto costOf = [&](std::array<std::size_t, 4> q) {
    std::sort(q.begin(), q.end());
    const double s0 = at[q[1]] - at[q[0]];
    const double s1 = at[q[2]] - at[q[1]];
    const double s2 = at[q[3]] - at[q[2]];
    const double s3 = at.back() - s0 - s1 - s2;
    return MapCost{ -(gain[q[0]] + gain[q[1]] + gain[q[2]] + gain[q[3]]), logRatio(s0, s2), logRatio(s1, s3) };
  };
  // The four largest gains (candidates come in that order): kept unless they fan.
  const std::array<std::size_t, 4> greedy{ candidates[0], candidates[1], candidates[2], candidates[3] };
  const MapCost greedyCost = costOf(greedy);
  if (std::max(greedyCost.ratio02, greedyCost.ratio13) <= std::log(FanningSideRatio))
  {
    std::vector<std::size_t> corners(greedy.begin(), greedy.end());
    std::sort(corners.begin(), corners.end());
    return { greedyCost.lost, corners };
  }
  std::sort(candidates.begin(), candidates.end());
  const std::size_t n = candidates.size();
  double best = std::numeric_limits<double>::max();
  MapCost bestCost = greedyCost;
  std::vector<std::size_t> corners;
  for (std::size_t a = 0; a < n; ++a)
  {
    for (std::size_t b = a + 1; b < n; ++b)
    {
      for (std::size_t c = b + 1; c < n; ++c)
      {
        for (std::size_t d = c + 1; d < n; ++d)
        {
          const MapCost cost = costOf({ candidates[a], candidates[b], candidates[c], candidates[d] });
          const double total =
            cost.lost + SideRatioPenalty * (cost.ratio02 * cost.ratio02 + cost.ratio13 * cost.ratio13);
          if (total < best - 1e-12)
          {
            best = total;
            bestCost = cost;
            corners = { candidates[a], candidates[b], candidates[c], candidates[d] };
          }
        }
      }
    }
  }
  // Against a primitive, only the fanning part of its ratios counts: a trapezoid stays a
  // map.
  auto fanning = [](double logRatio) {
    const double excess = std::max(0.0, logRatio - std::log(FanningSideRatio));
    return excess * excess;
  };
  return { bestCost.lost + SideRatioPenalty * (fanning(bestCost.ratio02) + fanning(bestCost.ratio13)), corners };
}

} // namespace

std::vector<std::size_t> PointsOfUse(const SubmapTopology& topology, const EdgeUse& use)
{
  std::vector<std::size_t> points = topology.edges[use.edge].points;
  if (!use.forward)
  {
    std::reverse(points.begin(), points.end());
  }
  return points;
}

/// Virtual faces between progress reports (and abort checks) while they are cut into uses.
constexpr std::size_t CyclesPerReport = 1024;

SubmapTopology BuildSubmapTopology(const std::vector<Point2>& points,
  const std::vector<bool>& vertexHint, const std::vector<std::vector<std::size_t>>& cycles,
  double angleScale, const ProgressCallback& progress)
{
  SubmapTopology topology;
  topology.points = points;
  topology.isVertex = vertexHint;
  topology.isVertex.resize(points.size(), false);
  for (std::size_t c = 0; c < cycles.size(); ++c)
  {
    const std::vector<std::size_t>& cycle = cycles[c];
    if (cycle.size() < 3)
    {
      throw InputError("virtual face " + std::to_string(c) + " has fewer than 3 points");
    }
    for (std::size_t k = 0; k < cycle.size(); ++k)
    {
      const std::size_t a = cycle[k];
      const std::size_t b = cycle[(k + 1) % cycle.size()];
      if (a >= points.size() || b >= points.size())
      {
        throw InputError("virtual face " + std::to_string(c) + " refers to point " +
          std::to_string(std::max(a, b)) + ", past the " + std::to_string(points.size()) + " points");
      }
      if (a == b)
      {
        throw InputError("virtual face " + std::to_string(c) + " repeats point " +
          std::to_string(a) + " consecutively");
      }
    }
  }
  SegmentIndex index(points.size(), cycles);
  // A point meeting other than two edges is a vertex.
  for (std::size_t p = 0; p < points.size(); ++p)
  {
    const std::size_t neighbours = index.DistinctNeighbours(p);
    if (neighbours != 0 && neighbours != 2)
    {
      topology.isVertex[p] = true;
    }
  }
  for (const std::vector<std::size_t>& cycle : cycles)
  {
    if (std::none_of(cycle.begin(), cycle.end(), [&](std::size_t p) { return topology.isVertex[p]; }))
    {
      topology.isVertex[cycle[0]] = true; // a loop without corners: a circle, say
    }
  }
  ReportProgress(progress, 0.2);
  topology.faces.resize(cycles.size());
  const LoopProgress cycleProgress(progress, cycles.size(), 0.2, 0.6, CyclesPerReport);
  for (std::size_t c = 0; c < cycles.size(); ++c)
  {
    cycleProgress(c);
    topology.faces[c].uses = CutIntoUses(topology, index, cycles[c], c);
  }
  for (TopologyFace& face : topology.faces)
  {
    while (face.uses.size() < 3)
    {
      AddVertex(topology, face);
    }
  }
  SplitLoopsOfTwoEdges(topology);
  const LoopProgress angleProgress(progress, topology.faces.size(), 0.6, 1.0, CyclesPerReport);
  for (std::size_t f = 0; f < topology.faces.size(); ++f)
  {
    angleProgress(f);
    ComputeAngles(topology, topology.faces[f], angleScale);
  }
  return topology;
}

double CellAnglePenalty(double degrees)
{
  if (degrees <= 0.0)
  {
    return 2.0;
  }
  if (degrees >= 180.0)
  {
    return 1.0 + (degrees - 180.0) / 90.0; // a non-convex cell
  }
  return 1.0 - std::sin(degrees * Pi / 180.0);
}

void PickCorners(SubmapTopology& topology, const std::vector<bool>& noMap, const std::vector<bool>& mapOnly,
  const ProgressCallback& progress)
{
  constexpr std::size_t FacesPerReport = 4096;
  const LoopProgress faceProgress(progress, topology.faces.size(), 0.0, 1.0, FacesPerReport);
  for (std::size_t f = 0; f < topology.faces.size(); ++f)
  {
    faceProgress(f);
    TopologyFace& face = topology.faces[f];
    const std::size_t m = face.uses.size();
    // What making vertex i a corner instead of a side vertex saves.
    std::vector<double> gain(m);
    double allSides = 0.0;
    for (std::size_t i = 0; i < m; ++i)
    {
      const double asSide = 2.0 * CellAnglePenalty(0.5 * face.angles[i]);
      allSides += asSide;
      gain[i] = asSide - CellAnglePenalty(face.angles[i]);
    }
    std::vector<std::size_t> order(m);
    std::iota(order.begin(), order.end(), std::size_t{ 0 });
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return gain[a] > gain[b]; });
    // Polygon primitives: the k largest gains.
    double bestCost = 0.0;
    std::size_t bestCount = 0;
    double gained = 0.0;
    constexpr std::size_t MostPolygonSides = 12;
    for (std::size_t k = 1; k <= std::min(m, MostPolygonSides); ++k)
    {
      gained += gain[order[k - 1]];
      if (k < 3 || k == 4)
      {
        continue;
      }
      // A primitive's centre splits 360 degrees in k, and is an irregular node.
      const double cost = allSides - gained + static_cast<double>(k) * CellAnglePenalty(360.0 / static_cast<double>(k)) +
        IrregularNodePenalty;
      if (bestCount == 0 || cost < bestCost - 1e-12)
      {
        bestCost = cost;
        bestCount = k;
      }
    }
    face.corners.assign(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(bestCount));
    face.type = PatchType::Polygon;
    // A map: its cost depends on its sides' lengths too, so its four corners are searched
    // among the likeliest.
    if (m >= 4 && !(f < noMap.size() && noMap[f]))
    {
      const std::vector<std::size_t> candidates(
        order.begin(), order.begin() + static_cast<std::ptrdiff_t>(std::min(m, MostMapCornerCandidates)));
      const auto [lost, corners] = CheapestMapCorners(topology, face, gain, candidates);
      if (bestCount == 0 || allSides + lost < bestCost - 1e-12 || (f < mapOnly.size() && mapOnly[f]))
      {
        face.corners = corners;
        face.type = PatchType::Map;
      }
    }
    std::sort(face.corners.begin(), face.corners.end());
  }
}

} // namespace ags
