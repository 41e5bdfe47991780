// SPDX-License-Identifier: GPL-3.0-or-later
#include "LoopBridging.h"

#include "Faces.h"
#include "InputError.h"
#include "Release.h"
#include "SegmentGrid.h"
#include "Threads.h"
#include "Wedge.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>
#include <optional>
#include <sstream>
#include <tuple>
#include <unordered_map>

namespace ags
{
namespace
{

constexpr std::size_t CandidatesPerHole = 8;
/// Holes searched for bridges per block of a thread's work (a few ms).
constexpr std::size_t HolesPerBlock = 64;

bool EntersFaceAt(const FaceBoundary& boundary, std::size_t g, Point2 u)
{
  const double turn = CounterClockwiseAngle(boundary.EdgesAt(g).second, u);
  return turn > 0.0 && turn < boundary.AngleAt(g);
}

/// A bridge under consideration, between node `hole` of a hole and node `other` of another
/// loop.
struct Candidate
{
  double factor;
  std::size_t hole;
  std::size_t other;
  long long key; ///< the factor at 1e-9, so that near ties go by place, not rounding
  bool operator<(const Candidate& o) const
  {
    return std::tie(key, hole, other) < std::tie(o.key, o.hole, o.other);
  }
};

/// A node of another loop near a hole, with its place and loop at hand.
struct NearNode
{
  Point2 position;
  std::size_t node;
  std::size_t loop;
};

/// Where a round's holes look for bridges: out from `startRadius`, doubling while under
/// `stopRadius` and under 4 l_c past where the search starts, at the nodes of the loops
/// outside the hole's group (`groupOf`: each loop's group, the loops already joined).
struct SearchBand
{
  double startRadius;
  double stopRadius;
  const std::vector<std::size_t>& groupOf;
};

/// The nearest node of one other loop to a node of the hole so far.
struct Nearest
{
  std::size_t node;
  std::size_t loop;
  double distance;
};

class Bridger
{
public:
  Bridger(const FaceBoundary& boundary, const NotchDiagramOptions& options)
    : Boundary(boundary)
    , Options(options)
    , Nodes(NodeGrid(boundary, options.threads))
  {
  }

  std::vector<SplitLine> Join(const std::vector<SplitLine>& splitLines);

private:
  /// The grid of the boundary's nodes, built beside the grid of its segments that the
  /// admissibility tests need (each about 15 ms at 2·10^5 nodes).
  static SegmentGrid NodeGrid(const FaceBoundary& boundary, unsigned threads)
  {
    std::vector<Segment2> points;
    points.reserve(boundary.NodeCount());
    for (std::size_t g = 0; g < boundary.NodeCount(); ++g)
    {
      points.push_back({ boundary.Position(g), boundary.Position(g) });
    }
    std::optional<SegmentGrid> grid;
    OnThreads(ThreadCount(threads, 2, 1), [&](std::size_t thread) {
      if (thread == 0)
      {
        grid.emplace(std::move(points));
      }
      else
      {
        boundary.Segments();
      }
    });
    return std::move(*grid);
  }

  /// Whether the straight line between two nodes of different loops can be a bridge;
  /// `scratch`, for the boundary's grid, belongs to the calling thread.
  bool Admissible(std::size_t a, std::size_t b, SegmentGrid::Scratch& scratch) const
  {
    const Point2 p = this->Boundary.Position(a);
    const Point2 q = this->Boundary.Position(b);
    if (!EntersFaceAt(this->Boundary, a, q - p) || !EntersFaceAt(this->Boundary, b, p - q))
    {
      return false;
    }
    const std::size_t aBefore = this->Boundary.Previous(a);
    const std::size_t bBefore = this->Boundary.Previous(b);
    return !this->Boundary.Segments().Touches(p, q, scratch,
      [&](std::size_t s) { return s == a || s == aBefore || s == b || s == bBefore; });
  }

  /// The best admissible bridges from one hole to loops of other groups, searching out from
  /// the hole in boxes of doubling size, within the band, until some are found.
  void HoleCandidates(std::size_t loop, const SearchBand& band, SegmentGrid::Scratch& scratch,
    std::vector<Candidate>& out) const;
  /// HoleCandidates of each hole of `holes`, in their order, on the threads.
  std::vector<Candidate> EachHoleCandidates(const std::vector<std::size_t>& holes, const SearchBand& band) const;

  const FaceBoundary& Boundary;
  const NotchDiagramOptions& Options;
  SegmentGrid Nodes;
};

void Bridger::HoleCandidates(
  std::size_t loop, const SearchBand& band, SegmentGrid::Scratch& scratch, std::vector<Candidate>& out) const
{
  const std::size_t group = band.groupOf[loop];
  const auto outside = [&](std::size_t node) { return band.groupOf[this->Boundary.LoopOf(node)] != group; };
  const auto members = this->Boundary.LoopRange(loop);
  const double lc = this->Boundary.CharacteristicLength;
  std::vector<Candidate> found;
  std::vector<Nearest> nearest;
  // Bridges start at the hole's vertices and at its extreme nodes in eight directions:
  // where orthogonal bridges leave a hole, without trying every node of a fine one.
  std::vector<std::size_t> starts;
  for (std::size_t a = members.first; a < members.second; ++a)
  {
    if (IsVertexKind(this->Boundary.Node(a).kind))
    {
      starts.push_back(a);
    }
  }
  for (int k = 0; k < 8; ++k)
  {
    const Point2 direction{ std::cos(k * Pi / 4.0), std::sin(k * Pi / 4.0) };
    std::size_t extreme = members.first;
    for (std::size_t a = members.first; a < members.second; ++a)
    {
      if (Dot(this->Boundary.Position(a), direction) > Dot(this->Boundary.Position(extreme), direction))
      {
        extreme = a;
      }
    }
    starts.push_back(extreme);
  }
  std::sort(starts.begin(), starts.end());
  starts.erase(std::unique(starts.begin(), starts.end()), starts.end());
  // Start where the nearest node of another loop is, found from one node of the hole.
  const Point2 probe = this->Boundary.Position(members.first);
  double startRadius = band.startRadius;
  for (double reach = startRadius; reach < std::min(band.stopRadius, 4.0 * lc + band.startRadius); reach *= 2.0)
  {
    bool any = false;
    this->Nodes.VisitBox({ probe.x - reach, probe.y - reach }, { probe.x + reach, probe.y + reach },
      [&](std::size_t b) { any = any || outside(b); });
    if (any)
    {
      startRadius = std::max(startRadius, reach);
      break;
    }
  }
  std::vector<NearNode> near;
  for (double radius = startRadius; radius < std::min(band.stopRadius, 4.0 * lc + startRadius); radius *= 2.0)
  {
    // The other loops' nodes in the box of every start's box, gathered once in the grid's
    // order: each start's own box then picks its nodes from them in the order its own walk
    // of the grid would meet them (the first of equally near nodes wins).
    Point2 low{ HUGE_VAL, HUGE_VAL };
    Point2 high{ -HUGE_VAL, -HUGE_VAL };
    for (std::size_t a : starts)
    {
      const Point2 p = this->Boundary.Position(a);
      low = { std::min(low.x, p.x - radius), std::min(low.y, p.y - radius) };
      high = { std::max(high.x, p.x + radius), std::max(high.y, p.y + radius) };
    }
    near.clear();
    this->Nodes.VisitBox(low, high, [&](std::size_t b) {
      if (outside(b))
      {
        near.push_back({ this->Nodes[b].a, b, this->Boundary.LoopOf(b) });
      }
    });
    found.clear();
    for (std::size_t a : starts)
    {
      // The nearest node of each other loop in reach: a bridge from a to a farther node of
      // the same loop is longer and rarely better.
      const Point2 p = this->Boundary.Position(a);
      const Point2 boxLow{ p.x - radius, p.y - radius };
      const Point2 boxHigh{ p.x + radius, p.y + radius };
      nearest.clear();
      for (const NearNode& node : near)
      {
        if (!BoxesMeet({ node.position, node.position }, boxLow, boxHigh))
        {
          continue;
        }
        const double distance = Length(node.position - p);
        if (distance > radius)
        {
          continue;
        }
        const auto at = std::find_if(nearest.begin(), nearest.end(),
          [&](const Nearest& n) { return n.loop == node.loop; });
        if (at == nearest.end())
        {
          nearest.push_back({ node.node, node.loop, distance });
        }
        else if (distance < at->distance)
        {
          *at = { node.node, node.loop, distance };
        }
      }
      for (const Nearest& pick : nearest)
      {
        const Point2 q = this->Boundary.Position(pick.node);
        const double factor = SplitLineFactor(p, q, this->Boundary.EdgesAt(a),
          this->Boundary.EdgesAt(pick.node), this->Options.angleWeight, this->Options.lengthWeight, lc);
        found.push_back({ factor, a, pick.node, std::llround(factor * 1e9) });
      }
    }
    std::sort(found.begin(), found.end());
    std::size_t kept = 0;
    for (const Candidate& candidate : found)
    {
      if (kept == CandidatesPerHole)
      {
        break;
      }
      if (this->Admissible(candidate.hole, candidate.other, scratch))
      {
        out.push_back(candidate);
        ++kept;
      }
    }
    if (kept > 0)
    {
      return;
    }
  }
}

std::vector<Candidate> Bridger::EachHoleCandidates(
  const std::vector<std::size_t>& holes, const SearchBand& band) const
{
  // Each hole's search reads only the boundary: blocks of holes go to whichever thread is
  // free, each block's candidates into a slot of its own, joined in block order (the list
  // one thread finds).
  const std::size_t blocks = (holes.size() + HolesPerBlock - 1) / HolesPerBlock;
  std::vector<std::vector<Candidate>> slots(blocks);
  const std::size_t threads = ThreadCount(this->Options.threads, holes.size(), 2 * HolesPerBlock);
  std::vector<std::unique_ptr<SegmentGrid::Scratch>> scratches(threads);
  ForEachItem(blocks, threads, [&](std::size_t thread, std::size_t b) {
    if (!scratches[thread])
    {
      scratches[thread] = std::make_unique<SegmentGrid::Scratch>(this->Boundary.Segments());
    }
    const std::size_t last = std::min(holes.size(), (b + 1) * HolesPerBlock);
    for (std::size_t h = b * HolesPerBlock; h < last; ++h)
    {
      this->HoleCandidates(holes[h], band, *scratches[thread], slots[b]);
    }
  }, [](std::size_t) {});
  std::vector<Candidate> candidates;
  for (std::vector<Candidate>& slot : slots)
  {
    candidates.insert(candidates.end(), slot.begin(), slot.end());
    Release(slot);
  }
  return candidates;
}

std::vector<SplitLine> Bridger::Join(const std::vector<SplitLine>& splitLines)
{
  const std::size_t loops = this->Boundary.LoopCount();
  std::vector<SplitLine> bridges;
  std::vector<std::size_t> parent(loops);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](std::size_t x) {
    while (parent[x] != x)
    {
      x = parent[x] = parent[parent[x]];
    }
    return x;
  };
  std::vector<bool> nodeUsed(this->Boundary.NodeCount(), false);
  // Split lines are obstacles; those between two loops already join them.
  std::vector<Segment2> placed;
  for (const SplitLine& line : splitLines)
  {
    placed.push_back({ line.start, line.end });
    if (line.endsOnLine == SplitLine::NoLine)
    {
      parent[find(line.from.loop)] = find(line.to.loop);
    }
  }

  // Kruskal over the candidates of all holes: the cheapest bridges that join two groups of
  // loops, cross no bridge already placed and share no node with one. Holes left apart
  // search again, farther, at the loops outside their own group only: a block of holes
  // joined to each other far from the outer loop found only each other, and could not be
  // joined. Each later round searches a band of radii up to 8 times its start, the last
  // one unbounded: the holes deep inside a block of 10^4 searched out to the block's edge
  // (1.8 s), though its outer holes reach the outer loop at 8 element sizes.
  constexpr int Rounds = 4;
  double radius = this->Options.elementSize;
  std::vector<std::size_t> groupOf(loops);
  for (int round = 0; round < Rounds; ++round, radius *= 8.0)
  {
    std::vector<std::size_t> apart;
    for (std::size_t l = 0; l < loops; ++l)
    {
      groupOf[l] = find(l);
      if (l > 0 && groupOf[l] != groupOf[0])
      {
        apart.push_back(l);
      }
    }
    const bool bounded = round > 0 && round + 1 < Rounds;
    std::vector<Candidate> candidates =
      this->EachHoleCandidates(apart, { radius, bounded ? 8.0 * radius : HUGE_VAL, groupOf });
    std::sort(candidates.begin(), candidates.end());
    const SegmentGrid existing(placed);
    // Bridges placed in this round, bucketed by cell so that each test looks at few.
    const double cell = 4.0 * this->Options.elementSize;
    std::unordered_map<long long, std::vector<std::size_t>> addedCells;
    std::vector<Segment2> added;
    auto forCells = [&](const Segment2& s, auto&& visit) {
      const Segment2 box = BoxOf(s);
      const auto lowX = static_cast<long long>(std::floor(box.a.x / cell));
      const auto highX = static_cast<long long>(std::floor(box.b.x / cell));
      const auto lowY = static_cast<long long>(std::floor(box.a.y / cell));
      const auto highY = static_cast<long long>(std::floor(box.b.y / cell));
      for (long long x = lowX; x <= highX; ++x)
      {
        for (long long y = lowY; y <= highY; ++y)
        {
          visit(x * 73856093LL ^ y * 19349663LL);
        }
      }
    };
    for (const Candidate& candidate : candidates)
    {
      const std::size_t a = this->Boundary.LoopOf(candidate.hole);
      const std::size_t b = this->Boundary.LoopOf(candidate.other);
      if (find(a) == find(b) || nodeUsed[candidate.hole] || nodeUsed[candidate.other])
      {
        continue;
      }
      const Segment2 line{ this->Boundary.Position(candidate.hole),
        this->Boundary.Position(candidate.other) };
      // Touching counts, exactly; a line merely collinear with the bridge elsewhere does not.
      const auto crosses = [&](const Segment2& s) { return SegmentsMeet(line, s); };
      bool blocked = false;
      forCells(line, [&](long long key) {
        const auto bucket = addedCells.find(key);
        if (bucket != addedCells.end())
        {
          for (std::size_t i : bucket->second)
          {
            blocked = blocked || crosses(added[i]);
          }
        }
      });
      const Segment2 lineBox = BoxOf(line);
      existing.VisitBox(lineBox.a, lineBox.b, [&](std::size_t s) { blocked = blocked || crosses(existing[s]); });
      if (blocked)
      {
        continue;
      }
      parent[find(a)] = find(b);
      nodeUsed[candidate.hole] = nodeUsed[candidate.other] = true;
      forCells(line, [&](long long key) { addedCells[key].push_back(added.size()); });
      added.push_back(line);
      SplitLine bridge;
      bridge.from = this->Boundary.Place(candidate.hole, 0.0);
      bridge.to = this->Boundary.Place(candidate.other, 0.0);
      bridge.start = line.a;
      bridge.end = line.b;
      bridge.factor = candidate.factor;
      bridges.push_back(bridge);
    }
    placed.insert(placed.end(), added.begin(), added.end());
    bool joined = true;
    for (std::size_t l = 1; l < loops; ++l)
    {
      joined = joined && find(l) == find(0);
    }
    if (joined)
    {
      return bridges;
    }
  }
  for (std::size_t l = 1; l < loops; ++l)
  {
    if (find(l) != find(0))
    {
      throw InputError("hole loop " + std::to_string(l) +
        " of the face cannot be joined to the outer loop by a bridge that stays inside the "
        "face and crosses nothing");
    }
  }
  return bridges;
}

/// A split point closer than this fraction of the hole's node spacing (the detection spacing
/// it was discretized at) to a node goes on that node: a split point inserted beside a node
/// would leave a sliver of a segment (rounding put them 1e-15 apart where a ray met a hole
/// through a node).
constexpr double SplitSnapFraction = 0.01;

/// Where the ray from `origin` along `direction` first leaves through the loop: a node
/// (fraction 0), or the inside of a segment at a fraction along it. Which node or segment the
/// ray meets is decided by exact predicates, so that a ray through a node meets that node,
/// not both of its segments or neither; a point within `snap` of a node is that node.
std::pair<std::size_t, double> RayExit(
  const std::vector<BoundaryNode>& nodes, Point2 origin, Point2 direction, double snap)
{
  const std::size_t n = nodes.size();
  const Point2 through = origin + direction;
  std::vector<int> side(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    side[i] = SideOfLine(origin, through, nodes[i].position);
  }
  double nearest = HUGE_VAL;
  std::pair<std::size_t, double> exit{ 0, 0.0 };
  for (std::size_t i = 0; i < n; ++i)
  {
    const std::size_t next = (i + 1) % n;
    const Point2 a = nodes[i].position;
    const Point2 b = nodes[next].position;
    if (side[i] == 0)
    {
      // On the ray's line: the ray meets the node when the node lies ahead.
      const double along = Dot(a - origin, direction);
      if (along < nearest && SameRay(origin, through, a))
      {
        nearest = along;
        exit = { i, 0.0 };
      }
      continue;
    }
    if (side[i] * side[next] >= 0 || !RayMeetsSegment(origin, through, a, b))
    {
      continue; // a segment that ends on the line meets it at that node, found there
    }
    const Point2 d = b - a;
    const double t = std::clamp(Cross(origin - a, direction) / Cross(d, direction), 0.0, 1.0);
    const Point2 point = a + t * d;
    const double along = Dot(point - origin, direction);
    if (along < nearest)
    {
      nearest = along;
      const double length = Length(d);
      exit = t * length < snap ? std::make_pair(i, 0.0)
        : (1.0 - t) * length < snap ? std::make_pair(next, 0.0)
                                    : std::make_pair(i, t);
    }
  }
  return exit;
}

} // namespace

Point2 PrincipalDirection(const MarkedLoop& outer)
{
  // Directions modulo 90°: average 4θ, weighted by length.
  double c = 0.0;
  double s = 0.0;
  for (std::size_t i = 0; i < outer.nodes.size(); ++i)
  {
    const Point2 d = outer.nodes[(i + 1) % outer.nodes.size()].position - outer.nodes[i].position;
    const double angle = std::atan2(d.y, d.x);
    c += Length(d) * std::cos(4.0 * angle);
    s += Length(d) * std::sin(4.0 * angle);
  }
  const double angle = (c == 0.0 && s == 0.0) ? 0.0 : std::atan2(s, c) / 4.0;
  return { std::cos(angle), std::sin(angle) };
}

void SplitSmoothHoles(MarkedFace& face, int splits)
{
  if (splits <= 0 || face.loops.size() < 2)
  {
    return; // no holes
  }
  const Point2 principal = PrincipalDirection(face.loops.front());
  for (std::size_t l = 1; l < face.loops.size(); ++l)
  {
    std::vector<BoundaryNode>& nodes = face.loops[l].nodes;
    const auto has = [&nodes](VertexKind kind) {
      return std::any_of(nodes.begin(), nodes.end(), [kind](const BoundaryNode& n) { return n.kind == kind; });
    };
    const bool smooth = !has(VertexKind::Corner) && !has(VertexKind::Reflex);
    // A hole of corners none of them reflex (a regular 12-gon's are 210°, on the threshold,
    // and rounding decides) sends no split line of its own: only a bridge would reach it,
    // and its virtual face would walk the bridge both ways. It is split as a smooth hole is,
    // keeping its corners.
    const bool unsplit = !has(VertexKind::Reflex) && !has(VertexKind::VirtualReflex);
    if (!smooth && !unsplit)
    {
      continue;
    }
    if (smooth)
    {
      for (BoundaryNode& node : nodes)
      {
        node.kind = VertexKind::Boundary;
      }
    }
    std::vector<Point2> points;
    double perimeter = 0.0;
    for (std::size_t i = 0; i < nodes.size(); ++i)
    {
      points.push_back(nodes[i].position);
      perimeter += Length(nodes[(i + 1) % nodes.size()].position - nodes[i].position);
    }
    const double snap = SplitSnapFraction * perimeter / static_cast<double>(nodes.size());
    // The area centroid: the hole's centre for a circle however it is sampled. Taken from
    // the first point: coordinates far from the frame's origin would cancel.
    const Point2 reference = points.front();
    Point2 centroid;
    double twiceArea = 0.0;
    for (std::size_t i = 0; i < points.size(); ++i)
    {
      const Point2 a = points[i] - reference;
      const Point2 b = points[(i + 1) % points.size()] - reference;
      const double w = Cross(a, b);
      twiceArea += w;
      centroid = centroid + w * (a + b);
    }
    centroid = reference + (1.0 / (3.0 * twiceArea)) * centroid;

    std::vector<std::pair<std::size_t, double>> exits;
    for (int k = 0; k < splits; ++k)
    {
      const double turn = 2.0 * Pi * k / splits;
      const Point2 direction{ principal.x * std::cos(turn) - principal.y * std::sin(turn),
        principal.x * std::sin(turn) + principal.y * std::cos(turn) };
      exits.push_back(RayExit(nodes, centroid, direction, snap));
    }
    // Insert from the back so that earlier indices stay valid; a split on a node marks it.
    std::sort(exits.rbegin(), exits.rend());
    for (const auto& exit : exits)
    {
      if (exit.second == 0.0)
      {
        nodes[exit.first].kind = VertexKind::VirtualReflex;
        continue;
      }
      const Point2 a = nodes[exit.first].position;
      const Point2 b = nodes[(exit.first + 1) % nodes.size()].position;
      BoundaryNode split;
      split.position = a + exit.second * (b - a);
      split.kind = VertexKind::VirtualReflex;
      split.interiorAngle = CounterClockwiseAngle(b - split.position, a - split.position);
      nodes.insert(nodes.begin() + static_cast<std::ptrdiff_t>(exit.first) + 1, split);
    }
  }
}

std::vector<SplitLine> JoinLoops(const FaceBoundary& boundary, const NotchDiagramOptions& options,
  const std::vector<SplitLine>& splitLines)
{
  // A face without holes needs no bridge (nor the grid of its nodes).
  if (boundary.LoopCount() < 2)
  {
    return {};
  }
  return Bridger(boundary, options).Join(splitLines);
}

} // namespace ags
