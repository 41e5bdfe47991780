// SPDX-License-Identifier: GPL-3.0-or-later
#include "DiagramGraph.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

namespace ags
{
namespace
{

/// The far ends of the split lines on one loop, grouped by node: node i's are
/// ends[first[i] .. first[i + 1]), in order of t, each with its point id.
struct FarEnds
{
  using Ends = std::vector<std::pair<double, std::size_t>>;
  std::vector<std::size_t> first;
  Ends ends;

  /// The first end past those at the same place as `end`, or `last`.
  static Ends::iterator NextPlace(Ends::iterator end, Ends::iterator last)
  {
    const double t = end->first;
    while (end != last && end->first == t)
    {
      ++end;
    }
    return end;
  }

  /// The point id of the first end at or after (node, t) along the loop.
  std::size_t IdAtOrAfter(std::size_t node, double t) const
  {
    for (std::size_t i = node; i + 1 < this->first.size(); ++i)
    {
      for (std::size_t k = this->first[i]; k < this->first[i + 1]; ++k)
      {
        if (i > node || this->ends[k].first >= t)
        {
          return this->ends[k].second;
        }
      }
    }
    return 0; // none: every line's end is among them
  }
};

} // namespace

std::vector<Point2> DiagramGraph::Positions() const
{
  std::vector<Point2> positions;
  positions.reserve(this->points.size());
  for (const DiagramPoint& point : this->points)
  {
    positions.push_back(point.position);
  }
  return positions;
}

std::vector<std::vector<std::size_t>> DiagramGraph::VirtualEdges() const
{
  std::vector<std::vector<std::size_t>> edges = this->splitLines;
  edges.insert(edges.end(), this->bridges.begin(), this->bridges.end());
  return edges;
}

std::vector<bool> DiagramGraph::Vertices() const
{
  std::vector<bool> vertices;
  vertices.reserve(this->points.size());
  for (const DiagramPoint& point : this->points)
  {
    vertices.push_back(point.kind != VertexKind::Boundary);
  }
  return vertices;
}

DiagramGraph BuildDiagramGraph(const NotchDiagram& diagram, double elementSize)
{
  const MarkedFace& face = diagram.face;
  DiagramGraph graph;
  // The nodes and a far end per line, at least: grown point by point, a staircase's
  // 2 10^5 points were copied 18 times.
  std::size_t nodeCount = 0;
  for (const MarkedLoop& loop : face.loops)
  {
    nodeCount += loop.nodes.size();
  }
  graph.points.reserve(nodeCount + diagram.splitLines.size());
  auto add = [&graph](Point2 position, VertexKind kind, double angle, LoopPlace place) {
    graph.points.push_back({ position, kind, angle, place });
    return graph.points.size() - 1;
  };
  const LoopPlace notOnLoop{ DiagramPoint::NotOnLoop, 0, 0.0 };

  std::vector<std::vector<bool>> bridgeEnd(face.loops.size());
  for (std::size_t l = 0; l < face.loops.size(); ++l)
  {
    bridgeEnd[l].assign(face.loops[l].nodes.size(), false);
  }
  for (const SplitLine& bridge : diagram.bridges)
  {
    bridgeEnd[bridge.from.loop][bridge.from.node] = true;
    bridgeEnd[bridge.to.loop][bridge.to.node] = true;
  }
  // The split lines' far ends on the loops, by loop and node (a counting sort, in linear
  // time, and found again by node rather than by a binary search: 445,000 of them on the
  // 10^6 skyline), each node's by t, with its point id once it has one; ends at the same
  // place share one.
  std::vector<FarEnds> farEndsOf(face.loops.size());
  for (std::size_t l = 0; l < face.loops.size(); ++l)
  {
    farEndsOf[l].first.assign(face.loops[l].nodes.size() + 1, 0);
  }
  for (const SplitLine& line : diagram.splitLines)
  {
    if (line.endsOnLine == SplitLine::NoLine)
    {
      ++farEndsOf[line.to.loop].first[line.to.node + 1];
    }
  }
  for (FarEnds& ends : farEndsOf)
  {
    std::partial_sum(ends.first.begin(), ends.first.end(), ends.first.begin());
    ends.ends.resize(ends.first.back());
  }
  {
    std::vector<std::vector<std::size_t>> filled(face.loops.size());
    for (std::size_t l = 0; l < face.loops.size(); ++l)
    {
      filled[l].assign(farEndsOf[l].first.begin(), farEndsOf[l].first.end() - 1);
    }
    for (const SplitLine& line : diagram.splitLines)
    {
      if (line.endsOnLine == SplitLine::NoLine)
      {
        farEndsOf[line.to.loop].ends[filled[line.to.loop][line.to.node]++] = { line.to.t, 0 };
      }
    }
  }
  for (FarEnds& ends : farEndsOf)
  {
    for (std::size_t i = 0; i + 1 < ends.first.size(); ++i)
    {
      std::sort(ends.ends.begin() + static_cast<std::ptrdiff_t>(ends.first[i]),
        ends.ends.begin() + static_cast<std::ptrdiff_t>(ends.first[i + 1]));
    }
  }
  graph.loops.resize(face.loops.size());
  graph.nodePoints.resize(face.loops.size());
  for (std::size_t l = 0; l < face.loops.size(); ++l)
  {
    const std::vector<BoundaryNode>& nodes = face.loops[l].nodes;
    FarEnds& ends = farEndsOf[l];
    graph.nodePoints[l].reserve(nodes.size());
    graph.loops[l].reserve(nodes.size() + ends.ends.size());
    for (std::size_t i = 0; i < nodes.size(); ++i)
    {
      const BoundaryNode& node = nodes[i];
      VertexKind kind = bridgeEnd[l][i] ? VertexKind::Bridge : node.kind;
      auto end = ends.ends.begin() + static_cast<std::ptrdiff_t>(ends.first[i]);
      const auto last = ends.ends.begin() + static_cast<std::ptrdiff_t>(ends.first[i + 1]);
      if (end != last && end->first == 0.0)
      {
        if (kind == VertexKind::Boundary)
        {
          kind = VertexKind::Pair;
        }
        end = FarEnds::NextPlace(end, last);
      }
      graph.nodePoints[l].push_back(add(node.position, kind, node.interiorAngle, { l, i, 0.0 }));
      graph.loops[l].push_back(graph.nodePoints[l].back());
      const Point2 next = nodes[(i + 1) % nodes.size()].position;
      for (; end != last; end = FarEnds::NextPlace(end, last))
      {
        const double t = end->first;
        const std::size_t id =
          add(node.position + t * (next - node.position), VertexKind::Pair, 180.0, { l, i, t });
        for (auto same = end; same != last && same->first == t; ++same)
        {
          same->second = id;
        }
        graph.loops[l].push_back(id);
      }
    }
  }
  auto idOf = [&](const LoopPlace& p) {
    if (!(p.t > 0.0))
    {
      return graph.nodePoints[p.loop][p.node];
    }
    return farEndsOf[p.loop].IdAtOrAfter(p.node, p.t);
  };

  // Dent lines may end on an earlier line: an interior vertex on it, shared by the lines
  // that end on the same point of it from either side.
  std::vector<std::size_t> farEnds;
  farEnds.reserve(diagram.splitLines.size());
  std::vector<std::vector<std::pair<double, std::size_t>>> interior(diagram.splitLines.size());
  for (const SplitLine& line : diagram.splitLines)
  {
    if (line.endsOnLine == SplitLine::NoLine)
    {
      farEnds.push_back(idOf(line.to));
      continue;
    }
    const double along = Length(line.end - diagram.splitLines[line.endsOnLine].start);
    auto& onHit = interior[line.endsOnLine];
    const auto same = std::find_if(onHit.begin(), onHit.end(),
      [&](const auto& other) { return std::fabs(other.first - along) <= 1e-9 * elementSize; });
    if (same != onHit.end())
    {
      farEnds.push_back(same->second);
    }
    else
    {
      farEnds.push_back(add(line.end, VertexKind::Interior, 360.0, notOnLoop));
      onHit.emplace_back(along, farEnds.back());
    }
  }
  graph.splitLines.reserve(diagram.splitLines.size());
  for (std::size_t k = 0; k < diagram.splitLines.size(); ++k)
  {
    std::sort(interior[k].begin(), interior[k].end());
    std::vector<std::size_t> line;
    line.reserve(interior[k].size() + 2); // one allocation (a vector of one grew on the next)
    line.push_back(idOf(diagram.splitLines[k].from));
    for (const auto& onLine : interior[k])
    {
      line.push_back(onLine.second);
    }
    line.push_back(farEnds[k]);
    graph.splitLines.push_back(std::move(line));
  }
  // Bridges are discretized at ElementSize (paper 5.5): their inner points are plain
  // boundary nodes of the joined loop.
  for (const SplitLine& bridge : diagram.bridges)
  {
    std::vector<std::size_t> line{ idOf(bridge.from) };
    const auto steps = static_cast<int>(std::ceil(Length(bridge.end - bridge.start) / elementSize - 1e-9));
    for (int k = 1; k < steps; ++k)
    {
      const double t = static_cast<double>(k) / steps;
      line.push_back(add(bridge.start + t * (bridge.end - bridge.start), VertexKind::Boundary, 180.0, notOnLoop));
    }
    line.push_back(idOf(bridge.to));
    graph.bridges.push_back(std::move(line));
  }
  return graph;
}

} // namespace ags
