// SPDX-License-Identifier: GPL-3.0-or-later
#include "FaceColoring.h"

#include <algorithm>
#include <functional>
#include <queue>
#include <utility>

namespace ags
{
namespace
{

/// Per polygon, the other polygons it shares an edge with, in increasing order: polygon
/// p's are list[start[p] .. start[p + 1]).
struct Neighbourhood
{
  std::vector<std::size_t> start;
  std::vector<std::size_t> list;

  std::size_t Count(std::size_t p) const { return this->start[p + 1] - this->start[p]; }
  const std::size_t* Begin(std::size_t p) const { return this->list.data() + this->start[p]; }
  const std::size_t* End(std::size_t p) const { return this->list.data() + this->start[p + 1]; }
};

Neighbourhood Neighbours(const std::vector<std::vector<std::size_t>>& polygons)
{
  // Every edge under its lower point (a counting sort: the ids are a face's dense local
  // ids, and the polygons hold every boundary node, so sorting the edges cost as much as
  // walking the faces); the polygons sharing an edge are then in one short bucket.
  std::size_t idCount = 0;
  for (const auto& polygon : polygons)
  {
    for (std::size_t id : polygon)
    {
      idCount = std::max(idCount, id + 1);
    }
  }
  std::vector<std::size_t> bucketStart(idCount + 1, 0);
  for (const auto& polygon : polygons)
  {
    for (std::size_t k = 0; k < polygon.size(); ++k)
    {
      ++bucketStart[std::min(polygon[k], polygon[(k + 1) % polygon.size()]) + 1];
    }
  }
  for (std::size_t i = 0; i < idCount; ++i)
  {
    bucketStart[i + 1] += bucketStart[i];
  }
  // (higher point, polygon) per edge, bucket by bucket.
  std::vector<std::pair<std::size_t, std::size_t>> edges(bucketStart.back());
  std::vector<std::size_t> fill(bucketStart.begin(), bucketStart.end() - 1);
  for (std::size_t p = 0; p < polygons.size(); ++p)
  {
    const std::vector<std::size_t>& ids = polygons[p];
    for (std::size_t k = 0; k < ids.size(); ++k)
    {
      const std::size_t a = ids[k];
      const std::size_t b = ids[(k + 1) % ids.size()];
      edges[fill[std::min(a, b)]++] = { std::max(a, b), p };
    }
  }
  // The pairs of polygons that share an edge, each bucket's pairs visited in turn.
  const auto visitSharing = [&](auto&& visit) {
    for (std::size_t i = 0; i < idCount; ++i)
    {
      for (std::size_t e = bucketStart[i]; e < bucketStart[i + 1]; ++e)
      {
        for (std::size_t f = e + 1; f < bucketStart[i + 1]; ++f)
        {
          if (edges[e].first == edges[f].first && edges[e].second != edges[f].second)
          {
            visit(edges[e].second, edges[f].second);
          }
        }
      }
    }
  };
  // Both ways round, grouped by polygon (counted, then filled): one flat list, not a vector
  // per polygon. Each polygon's list is then sorted and made unique on its own, so that
  // nothing below depends on the point ids through the buckets' order: what one sort of
  // all the pairs gave, without its log factor.
  const std::size_t n = polygons.size();
  std::vector<std::size_t> filled(n + 1, 0);
  visitSharing([&](std::size_t p, std::size_t q) {
    ++filled[p + 1];
    ++filled[q + 1];
  });
  for (std::size_t p = 0; p < n; ++p)
  {
    filled[p + 1] += filled[p];
  }
  std::vector<std::size_t> all(filled.back());
  std::vector<std::size_t> groupStart(filled.begin(), filled.end());
  visitSharing([&](std::size_t p, std::size_t q) {
    all[filled[p]++] = q;
    all[filled[q]++] = p;
  });
  Neighbourhood neighbours;
  neighbours.start.assign(n + 1, 0);
  neighbours.list.reserve(all.size());
  for (std::size_t p = 0; p < n; ++p)
  {
    const auto first = all.begin() + static_cast<std::ptrdiff_t>(groupStart[p]);
    const auto last = all.begin() + static_cast<std::ptrdiff_t>(groupStart[p + 1]);
    std::sort(first, last);
    neighbours.list.insert(neighbours.list.end(), first, std::unique(first, last));
    neighbours.start[p + 1] = neighbours.list.size();
  }
  return neighbours;
}

} // namespace

std::vector<int> ColorNeighbours(
  const std::vector<std::vector<std::size_t>>& polygons, const ProgressCallback& progress)
{
  const Neighbourhood neighbours = Neighbours(polygons);
  ReportProgress(progress, 0.5);
  const std::size_t n = polygons.size();
  // Smallest-last order: take away the polygon of fewest remaining neighbours (the lowest
  // index among equals), again and again; a min-heap with stale entries skipped.
  std::vector<std::size_t> degree(n);
  using Entry = std::pair<std::size_t, std::size_t>; // (remaining neighbours, polygon)
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
  for (std::size_t p = 0; p < n; ++p)
  {
    degree[p] = neighbours.Count(p);
    heap.emplace(degree[p], p);
  }
  std::vector<bool> removed(n, false);
  std::vector<std::size_t> order;
  order.reserve(n);
  while (!heap.empty())
  {
    const auto [d, p] = heap.top();
    heap.pop();
    if (removed[p] || d != degree[p])
    {
      continue;
    }
    removed[p] = true;
    order.push_back(p);
    for (const std::size_t* q = neighbours.Begin(p); q != neighbours.End(p); ++q)
    {
      if (!removed[*q])
      {
        heap.emplace(--degree[*q], *q);
      }
    }
  }
  ReportProgress(progress, 0.8);
  // Coloured in the reverse order, each polygon meets at most as many coloured neighbours
  // as it had left when it was taken away: the colour it gets is at most that number.
  std::vector<int> color(n, -1);
  std::vector<bool> used;
  for (auto it = order.rbegin(); it != order.rend(); ++it)
  {
    used.assign(neighbours.Count(*it) + 1, false);
    for (const std::size_t* q = neighbours.Begin(*it); q != neighbours.End(*it); ++q)
    {
      if (color[*q] >= 0 && static_cast<std::size_t>(color[*q]) < used.size())
      {
        used[static_cast<std::size_t>(color[*q])] = true;
      }
    }
    color[*it] = static_cast<int>(std::find(used.begin(), used.end(), false) - used.begin());
  }
  // Renamed in the order the polygons first use them, so that polygon 0 has colour 0 and
  // a few faces that all meet have the colours of their ids.
  std::vector<int> renamed(n + 1, -1);
  int next = 0;
  for (int& c : color)
  {
    int& name = renamed[static_cast<std::size_t>(c)];
    if (name < 0)
    {
      name = next++;
    }
    c = name;
  }
  return color;
}

} // namespace ags
