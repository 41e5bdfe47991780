// SPDX-License-Identifier: GPL-3.0-or-later
#include "VirtualTopology.h"

#include "Faces.h"
#include "InputError.h"
#include "SegmentGrid.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>
#include <string>

namespace ags
{
namespace
{

struct HalfEdge
{
  std::size_t from;
  std::size_t to;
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
  // Split points along each segment, by parameter; crossings found once by their place.
  std::vector<std::vector<std::pair<double, std::size_t>>> splits(segments.size());
  std::map<std::pair<long long, long long>, std::size_t> crossings;
  double extent = 0.0;
  for (const Segment2& g : geometry)
  {
    extent = std::max({ extent, std::fabs(g.a.x), std::fabs(g.a.y), std::fabs(g.b.x), std::fabs(g.b.y) });
  }
  const double snap = 1e-10 * std::max(extent, 1e-300);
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
        constexpr double End = 1e-12;
        if (u < -End || u > 1.0 + End || v < -End || v > 1.0 + End)
        {
          return;
        }
        const bool uInside = u > End && u < 1.0 - End;
        const bool vInside = v > End && v < 1.0 - End;
        if (uInside && vInside)
        {
          // One interior vertex where lines cross, however many cross there.
          const Point2 p = s.a + u * d;
          const auto key = std::make_pair(std::llround(p.x / snap), std::llround(p.y / snap));
          const auto known = crossings.emplace(key, points.size());
          if (known.second)
          {
            points.push_back(p);
            ++added;
          }
          splits[i].emplace_back(u, known.first->second);
          splits[j].emplace_back(v, known.first->second);
        }
        else if (uInside)
        {
          // An end of segment j lies on segment i: segment i goes through that vertex.
          splits[i].emplace_back(u, v < 0.5 ? b.first : b.second);
        }
        else if (vInside)
        {
          splits[j].emplace_back(v, u < 0.5 ? a.first : a.second);
        }
      });
  }
  std::vector<std::pair<std::size_t, std::size_t>> pieces;
  for (std::size_t i = 0; i < segments.size(); ++i)
  {
    std::sort(splits[i].begin(), splits[i].end());
    std::size_t from = segments[i].first;
    for (const auto& split : splits[i])
    {
      if (split.second != from)
      {
        pieces.emplace_back(from, split.second);
        from = split.second;
      }
    }
    pieces.emplace_back(from, segments[i].second);
  }
  return pieces;
}

/// The faces of one walk, and for each half-edge its face, the face's interior angle at
/// the half-edge's start, and the half-edge that follows it.
struct Walk
{
  std::vector<std::vector<std::size_t>> faces;
  std::vector<std::size_t> faceOf;
  std::vector<double> angleAtStart;
  std::vector<std::size_t> nextOf;
};

constexpr std::size_t None = static_cast<std::size_t>(-1);

/// Whether two faces have exactly `count` vertices in common (the ends of their one shared
/// piece: any other common vertex would pinch their union).
bool MeetOnlyAt(std::vector<std::size_t> a, std::vector<std::size_t> b, std::size_t count)
{
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  std::vector<std::size_t> common;
  std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(common));
  return common.size() == count;
}

Walk WalkFaces(const std::vector<Point2>& at, const std::vector<HalfEdge>& halfEdges,
  std::size_t boundaryHalfEdges, const std::vector<bool>& removed)
{
  // At each vertex, its edges by angle: every edge once, leaving or (sub-edges) arriving.
  struct Direction
  {
    double angle;
    std::size_t other;
    std::size_t leave; ///< the half-edge from the vertex along it, or None for a sub-edge arriving
  };
  // One flat array, vertex by vertex (counted, then filled): no allocation per vertex.
  std::vector<std::size_t> first(at.size() + 1, 0);
  for (std::size_t h = 0; h < halfEdges.size(); ++h)
  {
    if (!removed[h])
    {
      ++first[halfEdges[h].from + 1];
      if (h < boundaryHalfEdges)
      {
        ++first[halfEdges[h].to + 1];
      }
    }
  }
  for (std::size_t v = 0; v < at.size(); ++v)
  {
    first[v + 1] += first[v];
  }
  std::vector<Direction> directions(first.back());
  std::vector<std::size_t> fill(first.begin(), first.end() - 1);
  for (std::size_t h = 0; h < halfEdges.size(); ++h)
  {
    if (removed[h])
    {
      continue;
    }
    const HalfEdge& edge = halfEdges[h];
    const Point2 d = at[edge.to] - at[edge.from];
    directions[fill[edge.from]++] = { std::atan2(d.y, d.x), edge.to, h };
    if (h < boundaryHalfEdges)
    {
      directions[fill[edge.to]++] = { std::atan2(-d.y, -d.x), edge.from, None };
    }
  }
  for (std::size_t v = 0; v < at.size(); ++v)
  {
    std::sort(directions.begin() + static_cast<std::ptrdiff_t>(first[v]),
      directions.begin() + static_cast<std::ptrdiff_t>(first[v + 1]),
      [](const Direction& a, const Direction& b) { return a.angle < b.angle; });
  }
  // Arriving at v from u: leave by the first direction clockwise from the way back.
  auto next = [&](std::size_t h) {
    const std::size_t v = halfEdges[h].to;
    const std::size_t u = halfEdges[h].from;
    const Direction* list = directions.data() + first[v];
    const std::size_t count = first[v + 1] - first[v];
    std::size_t index = 0;
    while (index < count &&
      !(list[index].other == u && (list[index].leave == None || halfEdges[list[index].leave].to == u)))
    {
      ++index;
    }
    for (std::size_t step = 0; step < count; ++step)
    {
      index = (index + count - 1) % count;
      if (list[index].leave != None)
      {
        return list[index].leave;
      }
    }
    return None;
  };

  Walk walk;
  walk.faceOf.assign(halfEdges.size(), None);
  walk.angleAtStart.assign(halfEdges.size(), 0.0);
  walk.nextOf.assign(halfEdges.size(), None);
  for (std::size_t start = 0; start < halfEdges.size(); ++start)
  {
    if (removed[start] || walk.faceOf[start] != None)
    {
      continue;
    }
    const std::size_t face = walk.faces.size();
    std::vector<std::size_t> cycle;
    std::size_t h = start;
    for (std::size_t guard = 0; guard <= halfEdges.size() && walk.faceOf[h] == None; ++guard)
    {
      walk.faceOf[h] = face;
      cycle.push_back(h);
      const std::size_t following = next(h);
      if (following == None)
      {
        break;
      }
      walk.nextOf[h] = following;
      h = following;
    }
    if (h != start || walk.nextOf[cycle.back()] != start)
    {
      const Point2 p = at[halfEdges[start].from];
      throw InputError("the virtual edges do not close into faces near (" + std::to_string(p.x) +
        ", " + std::to_string(p.y) + "): a split line crosses the boundary or leaves the face");
    }
    std::vector<Point2> polygon;
    std::vector<std::size_t> vertices;
    for (std::size_t e : cycle)
    {
      vertices.push_back(halfEdges[e].from);
      polygon.push_back(at[halfEdges[e].from]);
    }
    if (!(TwiceSignedArea(polygon) > 0.0))
    {
      throw InputError("a walk of the virtual topology closes clockwise near (" +
        std::to_string(polygon.front().x) + ", " + std::to_string(polygon.front().y) +
        "): a hole is not joined to the outer loop, or a virtual edge leaves the face");
    }
    const std::size_t n = cycle.size();
    for (std::size_t i = 0; i < n; ++i)
    {
      const Point2 previous = polygon[(i + n - 1) % n];
      const Point2 following = polygon[(i + 1) % n];
      walk.angleAtStart[cycle[i]] =
        CounterClockwiseAngle(following - polygon[i], previous - polygon[i]);
    }
    walk.faces.push_back(std::move(vertices));
  }
  return walk;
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

  const std::vector<Point2>& at = result.points;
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

  // Walk, then merge neighbours whose union is convex (maximality), and walk again, until
  // no two merge. A merge removes the virtual edge piece between them.
  std::vector<bool> removed(halfEdges.size(), false);
  Walk walk;
  for (;;)
  {
    walk = WalkFaces(at, halfEdges, boundaryHalfEdges, removed);
    const double limit = 180.0 + convexTolerance;
    // Only convex neighbours that share one piece merge: two pieces would leave a slit, and
    // a face beside a concave bend is no better for growing.
    std::vector<bool> convex(walk.faces.size(), true);
    std::map<std::pair<std::size_t, std::size_t>, int> shared;
    for (std::size_t h = 0; h < halfEdges.size(); ++h)
    {
      if (!removed[h])
      {
        convex[walk.faceOf[h]] = convex[walk.faceOf[h]] && walk.angleAtStart[h] <= limit;
      }
      if (h >= boundaryHalfEdges && (h - boundaryHalfEdges) % 2 == 0 && !removed[h])
      {
        ++shared[std::minmax(walk.faceOf[h], walk.faceOf[h + 1])];
      }
    }
    std::vector<bool> merged(walk.faces.size(), false);
    bool any = false;
    for (std::size_t h = boundaryHalfEdges; h < halfEdges.size(); h += 2)
    {
      const std::size_t twin = h + 1;
      if (removed[h])
      {
        continue;
      }
      const std::size_t p = walk.faceOf[h];
      const std::size_t q = walk.faceOf[twin];
      if (p == q || merged[p] || merged[q] || !convex[p] || !convex[q] ||
        shared[std::minmax(p, q)] != 1 || !MeetOnlyAt(walk.faces[p], walk.faces[q], 2))
      {
        continue;
      }
      const bool convexUnion = walk.angleAtStart[h] + walk.angleAtStart[walk.nextOf[twin]] <= limit &&
        walk.angleAtStart[twin] + walk.angleAtStart[walk.nextOf[h]] <= limit;
      if (convexUnion)
      {
        removed[h] = removed[twin] = true;
        merged[p] = merged[q] = true;
        any = true;
      }
    }
    if (!any)
    {
      break;
    }
  }

  for (std::vector<std::size_t>& vertices : walk.faces)
  {
    VirtualFace face;
    face.vertices = std::move(vertices);
    std::vector<Point2> polygon;
    for (std::size_t v : face.vertices)
    {
      polygon.push_back(at[v]);
    }
    face.area = 0.5 * TwiceSignedArea(polygon);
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
