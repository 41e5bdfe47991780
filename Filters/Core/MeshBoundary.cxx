// SPDX-License-Identifier: GPL-3.0-or-later
#include "MeshBoundary.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace ags
{

std::vector<BoundaryCycle> BoundaryCycles(const std::vector<Quad>& quads, const std::vector<unsigned char>& onBoundary)
{
  // Directed edges between boundary nodes, sorted by their undirected ends: an edge whose
  // reverse is not there has one quad.
  struct Edge
  {
    std::size_t from, to, quad;
    std::pair<std::size_t, std::size_t> Ends() const { return std::minmax(this->from, this->to); }
  };
  std::vector<Edge> edges;
  for (std::size_t q = 0; q < quads.size(); ++q)
  {
    for (std::size_t k = 0; k < 4; ++k)
    {
      const std::size_t a = quads[q][k];
      const std::size_t b = quads[q][(k + 1) % 4];
      if (onBoundary[a] && onBoundary[b])
      {
        edges.push_back({ a, b, q });
      }
    }
  }
  std::sort(edges.begin(), edges.end(), [](const Edge& x, const Edge& y) { return x.Ends() < y.Ends(); });
  constexpr std::size_t None = std::numeric_limits<std::size_t>::max();
  std::vector<std::size_t> next(onBoundary.size(), None);
  std::vector<std::size_t> quadOf(onBoundary.size(), None);
  for (std::size_t i = 0; i < edges.size();)
  {
    std::size_t j = i + 1;
    while (j < edges.size() && edges[j].Ends() == edges[i].Ends())
    {
      ++j;
    }
    if (j == i + 1)
    {
      const Edge& edge = edges[i];
      if (next[edge.from] != None)
      {
        throw std::logic_error("the mesh boundary branches at node " + std::to_string(edge.from));
      }
      next[edge.from] = edge.to;
      quadOf[edge.from] = edge.quad;
    }
    i = j;
  }
  std::vector<BoundaryCycle> cycles;
  std::vector<bool> visited(next.size(), false);
  for (std::size_t start = 0; start < next.size(); ++start)
  {
    if (next[start] == None || visited[start])
    {
      continue;
    }
    BoundaryCycle cycle;
    for (std::size_t node = start; !visited[node]; node = next[node])
    {
      if (next[node] == None)
      {
        throw std::logic_error("the mesh boundary ends at node " + std::to_string(node));
      }
      visited[node] = true;
      cycle.nodes.push_back(node);
      cycle.quads.push_back(quadOf[node]);
    }
    cycles.push_back(std::move(cycle));
  }
  return cycles;
}

std::vector<BoundaryPlace> PlaceCycle(const InputBoundary& boundary, const BoundaryCycle& cycle,
  const std::function<BoundaryPlace(std::size_t)>& known, const std::function<Vec3(std::size_t)>& position)
{
  const std::size_t n = cycle.nodes.size();
  std::vector<BoundaryPlace> places(n);
  std::vector<std::size_t> anchors; // positions in the cycle of the nodes with a known place
  for (std::size_t k = 0; k < n; ++k)
  {
    places[k] = known(cycle.nodes[k]);
    if (places[k].loop >= 0)
    {
      anchors.push_back(k);
    }
  }
  std::vector<Vec3> between;
  for (std::size_t a = 0; a < anchors.size(); ++a)
  {
    const std::size_t from = anchors[a];
    const std::size_t to = anchors[(a + 1) % anchors.size()]; // itself, with one anchor
    const auto loop = static_cast<std::size_t>(places[from].loop);
    if (places[to].loop != places[from].loop)
    {
      throw std::logic_error("the mesh boundary runs from loop " + std::to_string(places[from].loop) +
        " to loop " + std::to_string(places[to].loop));
    }
    between.clear();
    for (std::size_t k = (from + 1) % n; k != to; k = (k + 1) % n)
    {
      between.push_back(position(cycle.nodes[k]));
    }
    const std::vector<double> s = boundary.Follow(loop, places[from].s, places[to].s, between);
    for (std::size_t i = 0, k = (from + 1) % n; k != to; ++i, k = (k + 1) % n)
    {
      places[k] = { places[from].loop, s[i] };
    }
  }
  return places;
}

} // namespace ags
