// SPDX-License-Identifier: GPL-3.0-or-later
#include "DiagramGraph.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace ags
{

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
  // The split lines' far ends on the loops, by loop in loop order (node, then t), each
  // with its point id once it has one.
  using Place = std::pair<std::size_t, double>;
  std::vector<std::vector<std::pair<Place, std::size_t>>> placeIds(face.loops.size());
  for (const SplitLine& line : diagram.splitLines)
  {
    if (line.endsOnLine == SplitLine::NoLine)
    {
      placeIds[line.to.loop].push_back({ { line.to.node, line.to.t }, 0 });
    }
  }
  for (auto& places : placeIds)
  {
    std::sort(places.begin(), places.end());
    places.erase(std::unique(places.begin(), places.end(),
                   [](const auto& a, const auto& b) { return a.first == b.first; }),
      places.end());
  }
  graph.loops.resize(face.loops.size());
  graph.nodePoints.resize(face.loops.size());
  for (std::size_t l = 0; l < face.loops.size(); ++l)
  {
    const std::vector<BoundaryNode>& nodes = face.loops[l].nodes;
    auto place = placeIds[l].begin();
    for (std::size_t i = 0; i < nodes.size(); ++i)
    {
      const BoundaryNode& node = nodes[i];
      VertexKind kind = bridgeEnd[l][i] ? VertexKind::Bridge : node.kind;
      if (place != placeIds[l].end() && place->first == Place{ i, 0.0 })
      {
        if (kind == VertexKind::Boundary)
        {
          kind = VertexKind::Pair;
        }
        ++place;
      }
      graph.nodePoints[l].push_back(add(node.position, kind, node.interiorAngle, { l, i, 0.0 }));
      graph.loops[l].push_back(graph.nodePoints[l].back());
      const Point2 next = nodes[(i + 1) % nodes.size()].position;
      for (; place != placeIds[l].end() && place->first.first == i; ++place)
      {
        const double t = place->first.second;
        place->second = add(node.position + t * (next - node.position), VertexKind::Pair, 180.0, { l, i, t });
        graph.loops[l].push_back(place->second);
      }
    }
  }
  auto idOf = [&](const LoopPlace& p) {
    if (!(p.t > 0.0))
    {
      return graph.nodePoints[p.loop][p.node];
    }
    const auto& places = placeIds[p.loop];
    const Place key{ p.node, p.t };
    return std::lower_bound(places.begin(), places.end(), key,
      [](const auto& entry, const Place& k) { return entry.first < k; })->second;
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
  for (std::size_t k = 0; k < diagram.splitLines.size(); ++k)
  {
    std::sort(interior[k].begin(), interior[k].end());
    std::vector<std::size_t> line{ idOf(diagram.splitLines[k].from) };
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
