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
  // The quads' edges between boundary nodes, by their start node (counted, then placed):
  // an edge whose reverse is not among them has one quad.
  const std::size_t nodeCount = onBoundary.size();
  std::vector<std::size_t> firstEdge(nodeCount + 1, 0);
  auto forEachEdge = [&](auto&& visit) {
    for (std::size_t q = 0; q < quads.size(); ++q)
    {
      for (std::size_t k = 0; k < 4; ++k)
      {
        const std::size_t a = quads[q][k];
        const std::size_t b = quads[q][(k + 1) % 4];
        if (onBoundary[a] && onBoundary[b])
        {
          visit(a, b, q);
        }
      }
    }
  };
  forEachEdge([&](std::size_t a, std::size_t, std::size_t) { ++firstEdge[a + 1]; });
  for (std::size_t n = 0; n < nodeCount; ++n)
  {
    firstEdge[n + 1] += firstEdge[n];
  }
  std::vector<std::size_t> target(firstEdge.back());
  std::vector<std::size_t> quadOfEdge(firstEdge.back());
  std::vector<std::size_t> filled(firstEdge.begin(), firstEdge.end() - 1);
  forEachEdge([&](std::size_t a, std::size_t b, std::size_t q) {
    target[filled[a]] = b;
    quadOfEdge[filled[a]++] = q;
  });
  constexpr std::size_t None = std::numeric_limits<std::size_t>::max();
  std::vector<std::size_t> next(nodeCount, None);
  std::vector<std::size_t> quadOf(nodeCount, None);
  for (std::size_t a = 0; a < nodeCount; ++a)
  {
    for (std::size_t e = firstEdge[a]; e < firstEdge[a + 1]; ++e)
    {
      const std::size_t b = target[e];
      const auto reverse = std::find(target.begin() + static_cast<std::ptrdiff_t>(firstEdge[b]),
        target.begin() + static_cast<std::ptrdiff_t>(firstEdge[b + 1]), a);
      if (reverse != target.begin() + static_cast<std::ptrdiff_t>(firstEdge[b + 1]))
      {
        continue;
      }
      if (next[a] != None)
      {
        throw std::logic_error("the mesh boundary branches at node " + std::to_string(a));
      }
      next[a] = b;
      quadOf[a] = quadOfEdge[e];
    }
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
  std::vector<double> s;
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
    boundary.Follow(loop, places[from].s, places[to].s, between, s);
    for (std::size_t i = 0, k = (from + 1) % n; k != to; ++i, k = (k + 1) % n)
    {
      places[k] = { places[from].loop, s[i] };
    }
  }
  return places;
}

} // namespace ags
