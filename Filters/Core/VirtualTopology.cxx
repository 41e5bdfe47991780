// SPDX-License-Identifier: GPL-3.0-or-later
#include "VirtualTopology.h"

#include "Faces.h"
#include "InputError.h"
#include "SegmentGrid.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace ags
{
namespace
{

struct HalfEdge
{
  std::size_t from;
  std::size_t to;
  bool used = false;
};

/// Splits crossing virtual segments at their crossings; returns the pieces.
std::vector<std::pair<std::size_t, std::size_t>> SplitAtCrossings(std::vector<Point2>& points,
  const std::vector<std::pair<std::size_t, std::size_t>>& segments, std::size_t& added)
{
  std::vector<Segment2> geometry;
  for (const auto& s : segments)
  {
    geometry.push_back({ points[s.first], points[s.second] });
  }
  const SegmentGrid grid(geometry);
  // Split points along each segment, by parameter.
  std::vector<std::vector<std::pair<double, std::size_t>>> splits(segments.size());
  for (std::size_t i = 0; i < segments.size(); ++i)
  {
    const Segment2& s = geometry[i];
    grid.VisitBox({ std::min(s.a.x, s.b.x), std::min(s.a.y, s.b.y) },
      { std::max(s.a.x, s.b.x), std::max(s.a.y, s.b.y) }, [&](std::size_t j) {
        if (j <= i)
        {
          return;
        }
        const auto& a = segments[i];
        const auto& b = segments[j];
        if (a.first == b.first || a.first == b.second || a.second == b.first || a.second == b.second)
        {
          return; // segments that share an end meet there, not in a crossing
        }
        const Segment2& t = geometry[j];
        const Point2 d = s.b - s.a;
        const Point2 e = t.b - t.a;
        const double denominator = Cross(d, e);
        if (denominator == 0.0)
        {
          return;
        }
        const double u = Cross(t.a - s.a, e) / denominator;
        const double v = Cross(t.a - s.a, d) / denominator;
        if (u <= 0.0 || u >= 1.0 || v <= 0.0 || v >= 1.0)
        {
          return;
        }
        points.push_back(s.a + u * d);
        ++added;
        splits[i].emplace_back(u, points.size() - 1);
        splits[j].emplace_back(v, points.size() - 1);
      });
  }
  std::vector<std::pair<std::size_t, std::size_t>> pieces;
  for (std::size_t i = 0; i < segments.size(); ++i)
  {
    std::sort(splits[i].begin(), splits[i].end());
    std::size_t from = segments[i].first;
    for (const auto& split : splits[i])
    {
      pieces.emplace_back(from, split.second);
      from = split.second;
    }
    pieces.emplace_back(from, segments[i].second);
  }
  return pieces;
}

} // namespace

VirtualTopologyResult BuildVirtualFaces(const std::vector<Point2>& points,
  const std::vector<std::vector<std::size_t>>& loops,
  const std::vector<std::vector<std::size_t>>& virtualEdges, double cornerAngle,
  double convexTolerance, const std::vector<std::string>& edgeNames)
{
  auto edgeName = [&](std::size_t e) {
    return e < edgeNames.size() ? edgeNames[e] : "virtual edge " + std::to_string(e);
  };
  VirtualTopologyResult result;
  result.points = points;
  std::vector<HalfEdge> halfEdges;
  // Sub-edges: once, in loop order, which keeps the face on their left.
  for (const std::vector<std::size_t>& loop : loops)
  {
    for (std::size_t k = 0; k < loop.size(); ++k)
    {
      halfEdges.push_back({ loop[k], loop[(k + 1) % loop.size()] });
    }
  }
  const std::size_t boundaryHalfEdges = halfEdges.size();
  std::vector<std::pair<std::size_t, std::size_t>> segments;
  for (const std::vector<std::size_t>& edge : virtualEdges)
  {
    for (std::size_t k = 0; k + 1 < edge.size(); ++k)
    {
      segments.emplace_back(edge[k], edge[k + 1]);
    }
  }
  for (const auto& piece : SplitAtCrossings(result.points, segments, result.interiorVertexCount))
  {
    // Virtual edges: once from each side.
    halfEdges.push_back({ piece.first, piece.second });
    halfEdges.push_back({ piece.second, piece.first });
  }

  // At each vertex, the edges leaving it by angle; each edge is one direction there.
  const std::vector<Point2>& at = result.points;
  std::vector<std::vector<std::size_t>> leaving(at.size());
  std::vector<std::vector<std::size_t>> arriving(at.size());
  for (std::size_t h = 0; h < halfEdges.size(); ++h)
  {
    leaving[halfEdges[h].from].push_back(h);
    arriving[halfEdges[h].to].push_back(h);
  }
  // An end of a virtual edge that nothing else meets dangles.
  std::vector<std::size_t> meetings(at.size(), 0);
  for (const HalfEdge& h : halfEdges)
  {
    ++meetings[h.from];
  }
  for (const std::vector<std::size_t>& loop : loops)
  {
    for (std::size_t v : loop)
    {
      ++meetings[v];
    }
  }
  for (std::size_t e = 0; e < virtualEdges.size(); ++e)
  {
    for (std::size_t v : { virtualEdges[e].front(), virtualEdges[e].back() })
    {
      if (meetings[v] < 2)
      {
        throw InputError(edgeName(e) + " dangles at (" + std::to_string(at[v].x) + ", " +
          std::to_string(at[v].y) + "): its end is on neither a loop nor another virtual edge");
      }
    }
  }
  // Directions at v: every incident edge once, leaving or (for sub-edges) arriving.
  struct Direction
  {
    double angle;
    std::size_t other;
    std::size_t leave; ///< the half-edge from v along it, or npos for a sub-edge arriving
  };
  constexpr std::size_t None = static_cast<std::size_t>(-1);
  std::vector<std::vector<Direction>> around(at.size());
  for (std::size_t v = 0; v < at.size(); ++v)
  {
    for (std::size_t h : leaving[v])
    {
      const Point2 d = at[halfEdges[h].to] - at[v];
      around[v].push_back({ std::atan2(d.y, d.x), halfEdges[h].to, h });
    }
    for (std::size_t h : arriving[v])
    {
      if (h < boundaryHalfEdges)
      {
        const Point2 d = at[halfEdges[h].from] - at[v];
        around[v].push_back({ std::atan2(d.y, d.x), halfEdges[h].from, None });
      }
    }
    std::sort(around[v].begin(), around[v].end(),
      [](const Direction& a, const Direction& b) { return a.angle < b.angle; });
  }
  auto next = [&](std::size_t h) {
    // Arriving at v from u: leave by the first direction clockwise from the way back.
    const std::size_t v = halfEdges[h].to;
    const std::size_t u = halfEdges[h].from;
    const std::vector<Direction>& list = around[v];
    const auto back = std::find_if(list.begin(), list.end(), [&](const Direction& d) {
      return d.other == u && (d.leave == None || halfEdges[d.leave].to == u);
    });
    std::size_t index = static_cast<std::size_t>(back - list.begin());
    for (std::size_t step = 0; step < list.size(); ++step)
    {
      index = (index + list.size() - 1) % list.size();
      if (list[index].leave != None)
      {
        return list[index].leave;
      }
    }
    return None;
  };

  for (std::size_t start = 0; start < halfEdges.size(); ++start)
  {
    if (halfEdges[start].used)
    {
      continue;
    }
    VirtualFace face;
    std::size_t h = start;
    for (std::size_t guard = 0; guard <= halfEdges.size(); ++guard)
    {
      if (h == None || (halfEdges[h].used && h != start))
      {
        throw InputError("the virtual edges do not close into faces near (" +
          std::to_string(at[halfEdges[start].from].x) + ", " +
          std::to_string(at[halfEdges[start].from].y) + "): a split line dangles or crosses the boundary");
      }
      if (halfEdges[h].used)
      {
        break; // back at the start
      }
      halfEdges[h].used = true;
      face.vertices.push_back(halfEdges[h].from);
      h = next(h);
    }
    std::vector<Point2> polygon;
    for (std::size_t v : face.vertices)
    {
      polygon.push_back(at[v]);
    }
    face.area = 0.5 * TwiceSignedArea(polygon);
    if (!(face.area > 0.0))
    {
      throw InputError("a walk of the virtual topology closes clockwise near (" +
        std::to_string(polygon.front().x) + ", " + std::to_string(polygon.front().y) +
        "): a hole is not joined to the outer loop, or a virtual edge dangles");
    }
    const std::size_t n = polygon.size();
    for (std::size_t i = 0; i < n; ++i)
    {
      const Point2 previous = polygon[(i + n - 1) % n];
      const Point2 following = polygon[(i + 1) % n];
      const double phi = CounterClockwiseAngle(following - polygon[i], previous - polygon[i]);
      face.maxInteriorAngle = std::max(face.maxInteriorAngle, phi);
      face.convex = face.convex && phi <= 180.0 + convexTolerance;
      face.logicalSides += std::fabs(180.0 - phi) > cornerAngle ? 1 : 0;
    }
    result.faces.push_back(std::move(face));
  }
  return result;
}

} // namespace ags
