// SPDX-License-Identifier: GPL-3.0-or-later
#include "FaceColoring.h"

#include <algorithm>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <queue>
#include <utility>

namespace ags
{
namespace
{

/// Per polygon, the other polygons it shares an edge with, in increasing order: polygon
/// p's are list[start[p] .. start[p + 1]). Counted in `Index`: 32 bits where every id and
/// count fits, which halves the memory of the 900,000 virtual faces of a 10^6-vertex face.
template <typename Index>
struct Neighbourhood
{
  std::vector<Index> start;
  std::vector<Index> list;

  Index Count(Index p) const { return this->start[p + 1] - this->start[p]; }
  const Index* Begin(Index p) const { return this->list.data() + this->start[p]; }
  const Index* End(Index p) const { return this->list.data() + this->start[p + 1]; }
};

/// Remaining neighbour counts below which polygons wait in bitsets for the smallest-last
/// order.
constexpr std::size_t FewNeighbours = 64;

/// A set of polygons, as bits in four levels (each bit of a level says whether a word of
/// the level below has one), so that the lowest is found in a few steps (the top level has
/// a word per 2^24 polygons); its words are allocated at the first insertion, for `n`
/// polygons.
class PolygonSet
{
public:
  static constexpr std::size_t LevelCount = 4;

  bool Empty() const { return this->Count == 0; }

  void Insert(std::size_t p, std::size_t n)
  {
    if (this->Levels[0].empty())
    {
      for (std::size_t level = 0; level < LevelCount; ++level)
      {
        n = (n + 63) / 64;
        this->Levels[level].assign(n, 0);
      }
    }
    for (std::size_t level = 0; level < LevelCount; ++level, p /= 64)
    {
      std::uint64_t& word = this->Levels[level][p / 64];
      const bool wasEmpty = word == 0;
      word |= std::uint64_t{ 1 } << (p % 64);
      if (!wasEmpty)
      {
        break;
      }
    }
    ++this->Count;
  }

  void Erase(std::size_t p)
  {
    for (std::size_t level = 0; level < LevelCount; ++level, p /= 64)
    {
      std::uint64_t& word = this->Levels[level][p / 64];
      word &= ~(std::uint64_t{ 1 } << (p % 64));
      if (word != 0)
      {
        break;
      }
    }
    --this->Count;
  }

  /// The lowest polygon of a set that is not empty.
  std::size_t Lowest() const
  {
    const std::vector<std::uint64_t>& top = this->Levels[LevelCount - 1];
    std::size_t at = static_cast<std::size_t>(
      std::find_if(top.begin(), top.end(), [](std::uint64_t word) { return word != 0; }) - top.begin());
    for (std::size_t level = LevelCount; level-- > 0;)
    {
      at = 64 * at + static_cast<std::size_t>(__builtin_ctzll(this->Levels[level][at]));
    }
    return at;
  }

private:
  std::vector<std::uint64_t> Levels[LevelCount]; ///< [0]: a bit per polygon
  std::size_t Count = 0;
};

/// None when the neighbour pairs do not fit in `Index` (many polygons on one edge).
template <typename Index>
std::optional<Neighbourhood<Index>> Neighbours(
  const std::vector<std::vector<std::size_t>>& polygons, std::size_t idCount)
{
  // Every edge under its lower point (a counting sort: the ids are a face's dense local
  // ids, and the polygons hold every boundary node, so sorting the edges cost as much as
  // walking the faces); the polygons sharing an edge are then in one short bucket.
  std::vector<Index> bucketStart(idCount + 1, 0);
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
  std::vector<std::pair<Index, Index>> edges(bucketStart.back());
  std::vector<Index> fill(bucketStart.begin(), bucketStart.end() - 1);
  for (std::size_t p = 0; p < polygons.size(); ++p)
  {
    const std::vector<std::size_t>& ids = polygons[p];
    for (std::size_t k = 0; k < ids.size(); ++k)
    {
      const std::size_t a = ids[k];
      const std::size_t b = ids[(k + 1) % ids.size()];
      edges[fill[std::min(a, b)]++] = { static_cast<Index>(std::max(a, b)), static_cast<Index>(p) };
    }
  }
  // The pairs of polygons that share an edge, each bucket's pairs visited in turn.
  const auto visitSharing = [&](auto&& visit) {
    for (std::size_t i = 0; i < idCount; ++i)
    {
      for (Index e = bucketStart[i]; e < bucketStart[i + 1]; ++e)
      {
        for (Index f = e + 1; f < bucketStart[i + 1]; ++f)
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
  std::vector<Index> filled(n + 1, 0);
  std::size_t pairs = 0;
  visitSharing([&](Index p, Index q) {
    ++filled[p + 1];
    ++filled[q + 1];
    ++pairs;
  });
  if (pairs >= std::numeric_limits<Index>::max() / 2)
  {
    return std::nullopt;
  }
  for (std::size_t p = 0; p < n; ++p)
  {
    filled[p + 1] += filled[p];
  }
  std::vector<Index> all(filled.back());
  std::vector<Index> groupStart(filled.begin(), filled.end());
  visitSharing([&](Index p, Index q) {
    all[filled[p]++] = q;
    all[filled[q]++] = p;
  });
  Neighbourhood<Index> neighbours;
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

/// None where Neighbours is.
template <typename Index>
std::optional<std::vector<int>> Color(
  const std::vector<std::vector<std::size_t>>& polygons, std::size_t idCount, const ProgressCallback& progress)
{
  const std::optional<Neighbourhood<Index>> found = Neighbours<Index>(polygons, idCount);
  if (!found)
  {
    return std::nullopt;
  }
  const Neighbourhood<Index>& neighbours = *found;
  ReportProgress(progress, 0.5);
  const auto n = static_cast<Index>(polygons.size());
  // Smallest-last order: take away the polygon of fewest remaining neighbours (the lowest
  // index among equals), again and again. The polygons of fewer than FewNeighbours wait in
  // a bitset per count (a min-heap of all of them, 900,000 at 10^6 vertices, took log-time
  // steps that miss the cache), the others in a min-heap with stale entries skipped.
  std::vector<Index> degree(n);
  std::vector<PolygonSet> few(FewNeighbours);
  using Entry = std::pair<Index, Index>; // (remaining neighbours, polygon)
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> many;
  auto wait = [&](Index p) {
    if (degree[p] < FewNeighbours)
    {
      few[degree[p]].Insert(p, n);
    }
    else
    {
      many.emplace(degree[p], p);
    }
  };
  for (Index p = 0; p < n; ++p)
  {
    degree[p] = neighbours.Count(p);
    wait(p);
  }
  std::vector<bool> removed(n, false);
  std::vector<Index> order;
  order.reserve(n);
  std::size_t fewest = 0; // no polygon waits in few[] below it
  while (order.size() < n)
  {
    while (fewest < FewNeighbours && few[fewest].Empty())
    {
      ++fewest;
    }
    Index p;
    if (fewest < FewNeighbours)
    {
      p = static_cast<Index>(few[fewest].Lowest());
      few[fewest].Erase(p);
    }
    else
    {
      for (p = many.top().second; removed[p] || many.top().first != degree[p]; p = many.top().second)
      {
        many.pop();
      }
      many.pop();
    }
    removed[p] = true;
    order.push_back(p);
    for (const Index* q = neighbours.Begin(p); q != neighbours.End(p); ++q)
    {
      if (!removed[*q])
      {
        if (degree[*q] < FewNeighbours)
        {
          few[degree[*q]].Erase(*q);
        }
        --degree[*q];
        wait(*q);
        fewest = std::min<std::size_t>(fewest, degree[*q]);
      }
    }
  }
  ReportProgress(progress, 0.8);
  // Coloured in the reverse order, each polygon meets at most as many coloured neighbours
  // as it had left when it was taken away: the colour it gets is at most that number.
  // The colours used around it as bits, 64 to a word (one word for all but the polygons of
  // 64 neighbours or more): the lowest unused one is the first word's lowest clear bit.
  std::vector<int> color(n, -1);
  std::vector<std::uint64_t> used;
  for (auto it = order.rbegin(); it != order.rend(); ++it)
  {
    const std::size_t candidates = neighbours.Count(*it) + 1;
    used.assign((candidates + 63) / 64, 0);
    for (const Index* q = neighbours.Begin(*it); q != neighbours.End(*it); ++q)
    {
      const auto c = static_cast<std::size_t>(color[*q]);
      if (color[*q] >= 0 && c < candidates)
      {
        used[c / 64] |= std::uint64_t{ 1 } << (c % 64);
      }
    }
    const auto word = static_cast<std::size_t>(
      std::find_if(used.begin(), used.end(), [](std::uint64_t bits) { return ~bits != 0; }) - used.begin());
    color[*it] = static_cast<int>(64 * word + static_cast<std::size_t>(__builtin_ctzll(~used[word])));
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

} // namespace

std::vector<int> ColorNeighbours(
  const std::vector<std::vector<std::size_t>>& polygons, const ProgressCallback& progress)
{
  std::size_t idCount = 0;
  std::size_t edgeCount = 0;
  for (const auto& polygon : polygons)
  {
    for (std::size_t id : polygon)
    {
      idCount = std::max(idCount, id + 1);
    }
    edgeCount += polygon.size();
  }
  // Counted in 32 bits where the edges, ids and polygons fit (and, as Neighbours checks,
  // the neighbour pairs).
  if (std::max({ edgeCount, idCount, polygons.size() }) < std::numeric_limits<std::uint32_t>::max())
  {
    if (auto colors = Color<std::uint32_t>(polygons, idCount, progress))
    {
      return *std::move(colors);
    }
  }
  return *Color<std::size_t>(polygons, idCount, progress);
}

} // namespace ags
