// SPDX-License-Identifier: GPL-3.0-or-later
#include "VirtualEdgeCheck.h"

#include "InputError.h"
#include "SegmentGrid.h"
#include "Wedge.h"

#include <limits>
#include <utility>

namespace ags
{
namespace
{
constexpr std::size_t NotOnBoundary = std::numeric_limits<std::size_t>::max();
}

void CheckVirtualEdgesInside(const std::vector<Point2>& points,
  const std::vector<std::vector<std::size_t>>& loops,
  const std::vector<std::vector<std::size_t>>& virtualEdges, const ItemNamer& edgeName,
  const PlaceNamer& placeName)
{
  // Each boundary node's neighbours along its loop: the face is on the loop's left.
  std::vector<std::pair<std::size_t, std::size_t>> around(points.size(), { NotOnBoundary, NotOnBoundary });
  std::size_t boundarySize = 0;
  for (const auto& loop : loops)
  {
    boundarySize += loop.size();
  }
  std::vector<Segment2> segments;
  segments.reserve(boundarySize);
  std::vector<std::pair<std::size_t, std::size_t>> segmentEnds;
  segmentEnds.reserve(boundarySize);
  for (const auto& loop : loops)
  {
    for (std::size_t k = 0; k < loop.size(); ++k)
    {
      const std::size_t next = loop[(k + 1) % loop.size()];
      around[loop[k]] = { loop[(k + loop.size() - 1) % loop.size()], next };
      segments.push_back({ points[loop[k]], points[next] });
      segmentEnds.emplace_back(loop[k], next);
    }
  }
  const SegmentGrid boundary(std::move(segments));
  auto onBoundary = [&](std::size_t id) { return around[id].first != NotOnBoundary; };
  for (std::size_t e = 0; e < virtualEdges.size(); ++e)
  {
    const auto& ids = virtualEdges[e];
    auto fail = [&](const std::string& what) {
      throw InputError(NameOf(edgeName, "virtual edge", e) + " leaves the face: " + what);
    };
    for (std::size_t k = 0; k + 1 < ids.size(); ++k)
    {
      const std::size_t a = ids[k];
      const std::size_t b = ids[k + 1];
      for (const auto& end : { std::make_pair(a, b), std::make_pair(b, a) })
      {
        const std::size_t v = end.first;
        if (onBoundary(v) &&
          !InsideWedge(points[v], points[around[v].second], points[around[v].first], points[end.second]))
        {
          fail("at its point " + PlaceOf(placeName, points[v]) +
            " on the boundary it runs outside the face or along its edge");
        }
      }
      const bool touches = boundary.Touches(points[a], points[b], [&](std::size_t s) {
        const auto& ends = segmentEnds[s];
        return (onBoundary(a) && (ends.first == a || ends.second == a)) ||
          (onBoundary(b) && (ends.first == b || ends.second == b));
      });
      if (touches)
      {
        fail("its piece from " + PlaceOf(placeName, points[a]) + " to " + PlaceOf(placeName, points[b]) +
          " crosses or touches the boundary");
      }
    }
  }
}

} // namespace ags
