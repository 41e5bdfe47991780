// SPDX-License-Identifier: GPL-3.0-or-later
#include "MovedBoundary.h"

#include "SegmentGrid.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace ags
{
namespace
{

using SegmentEnds = std::pair<std::size_t, std::size_t>; ///< the smaller point index first

SegmentEnds EndsOf(std::size_t a, std::size_t b)
{
  return { std::min(a, b), std::max(a, b) };
}

/// The segments that two cycles share or one walks twice, each once, in increasing order.
std::vector<SegmentEnds> SharedSegments(const std::vector<std::vector<std::size_t>>& cycles)
{
  std::vector<SegmentEnds> all;
  for (const std::vector<std::size_t>& cycle : cycles)
  {
    for (std::size_t k = 0; k < cycle.size(); ++k)
    {
      all.push_back(EndsOf(cycle[k], cycle[(k + 1) % cycle.size()]));
    }
  }
  std::sort(all.begin(), all.end());
  std::vector<SegmentEnds> shared;
  for (std::size_t k = 0; k + 1 < all.size(); ++k)
  {
    if (all[k] == all[k + 1] && (shared.empty() || shared.back() != all[k]))
    {
      shared.push_back(all[k]);
    }
  }
  return shared;
}

/// Feet closer than this, as a fraction of the segment, are one.
constexpr double SameFoot = 1e-9;

/// A bend of a shared segment: where along it (from its smaller point index) and by how much.
struct Bend
{
  double t;
  Point2 shift;
};

} // namespace

std::size_t BendSharedSegmentsBesideMovedPoints(std::vector<Point2>& points,
  std::vector<std::vector<std::size_t>>& cycles, const std::vector<MovedPoint>& moved)
{
  if (moved.empty())
  {
    return 0;
  }
  const std::vector<SegmentEnds> shared = SharedSegments(cycles);
  // The segments, then each move's box widened by its length: the pairs of meeting boxes
  // are the candidates.
  std::vector<Segment2> boxes;
  for (const auto& [a, b] : shared)
  {
    boxes.push_back({ points[a], points[b] });
  }
  for (const MovedPoint& m : moved)
  {
    const Point2 to = points[m.point];
    const double reach = Length(to - m.from);
    boxes.push_back({ { std::min(m.from.x, to.x) - reach, std::min(m.from.y, to.y) - reach },
      { std::max(m.from.x, to.x) + reach, std::max(m.from.y, to.y) + reach } });
  }
  std::map<std::size_t, std::vector<Bend>> bends; // per shared segment
  for (const auto& [i, j] : BoxPairs(boxes))
  {
    if (i >= shared.size() || j < shared.size())
    {
      continue; // two segments, or two moved points
    }
    const auto [a, b] = shared[i];
    const MovedPoint& m = moved[j - shared.size()];
    const Point2 shift = points[m.point] - m.from;
    const double reach = Length(shift);
    const Point2 start = points[a];
    const Point2 along = points[b] - start;
    const double length = Length(along);
    if (m.point == a || m.point == b || reach == 0.0 || length == 0.0)
    {
      continue;
    }
    const double t = Dot(m.from - start, along) / (length * length);
    const double before = Cross(along, m.from - start) / length;
    const double after = Cross(along, points[m.point] - start) / length;
    const bool nearEnds = t * length <= reach || (1.0 - t) * length <= reach;
    const bool crossed = before * after <= 0.0;
    const bool cameNear = std::fabs(after) < std::fabs(before) && std::fabs(after) < reach;
    if (!nearEnds && (crossed || cameNear))
    {
      bends[i].push_back({ t, shift });
    }
  }
  if (bends.empty())
  {
    return 0;
  }
  // The new points of each bent segment, in order from its smaller point index.
  const std::size_t first = points.size();
  std::map<SegmentEnds, std::vector<std::size_t>> inserted;
  for (auto& [segment, list] : bends)
  {
    std::sort(list.begin(), list.end(), [](const Bend& x, const Bend& y) { return x.t < y.t; });
    const auto [a, b] = shared[segment];
    std::vector<std::size_t>& added = inserted[shared[segment]];
    for (std::size_t k = 0; k < list.size(); ++k)
    {
      // Two moved points at one foot: the first bends the segment there.
      if (k > 0 && list[k].t - list[k - 1].t <= SameFoot)
      {
        continue;
      }
      points.push_back(points[a] + list[k].t * (points[b] - points[a]) + list[k].shift);
      added.push_back(points.size() - 1);
    }
  }
  for (std::vector<std::size_t>& cycle : cycles)
  {
    std::vector<std::size_t> bent;
    for (std::size_t k = 0; k < cycle.size(); ++k)
    {
      const std::size_t here = cycle[k];
      const std::size_t next = cycle[(k + 1) % cycle.size()];
      bent.push_back(here);
      const auto found = inserted.find(EndsOf(here, next));
      if (found == inserted.end())
      {
        continue;
      }
      if (here < next)
      {
        bent.insert(bent.end(), found->second.begin(), found->second.end());
      }
      else
      {
        bent.insert(bent.end(), found->second.rbegin(), found->second.rend());
      }
    }
    cycle = std::move(bent);
  }
  return points.size() - first;
}

} // namespace ags
