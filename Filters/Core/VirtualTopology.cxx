// SPDX-License-Identifier: GPL-3.0-or-later
#include "VirtualTopology.h"

#include "Faces.h"
#include "InputError.h"
#include "Release.h"
#include "SegmentGrid.h"
#include "StoppedLines.h"
#include "Threads.h"
#include "Wedge.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <string>

namespace ags
{
namespace
{

/// Point and half-edge ids of the walk, in 32 bits: its per-half-edge arrays are stage 3's
/// peak (2.5·10^6 half-edges at 10^6 vertices); BuildVirtualFaces refuses larger faces.
using Id = std::uint32_t;
constexpr Id None = std::numeric_limits<Id>::max();

/// Vertices (or half-edges) per thread at least for the walk's passes over them.
constexpr std::size_t VerticesPerThread = 1 << 15;

struct HalfEdge
{
  Id from;
  Id to;
};

/// Splits crossing virtual segments at their crossings; returns the pieces. The crossings
/// are new points, numbered after `points`, and go into `crossingPoints`. The pairs that
/// may cross are found on `threads` threads.
std::vector<std::pair<std::size_t, std::size_t>> SplitAtCrossings(const std::vector<Point2>& points,
  const std::vector<std::pair<std::size_t, std::size_t>>& segments, std::vector<Point2>& crossingPoints,
  unsigned threads)
{
  std::vector<Segment2> geometry;
  geometry.reserve(segments.size());
  for (const auto& s : segments)
  {
    geometry.push_back({ points[s.first], points[s.second] });
  }
  // Split points along each segment, by parameter; crossings found once by their place.
  std::vector<std::vector<std::pair<double, std::size_t>>> splits(segments.size());
  std::map<std::pair<long long, long long>, std::size_t> crossings;
  // Crossings closer than a 1e-10th of the face's size are one. Measured from the face's own
  // corner, so that neither the snap nor the rounding grows with the face's distance from
  // the origin (a face 1e-3 across at 1e6 merged crossings a tenth of its size apart).
  Point2 low{ HUGE_VAL, HUGE_VAL };
  Point2 high{ -HUGE_VAL, -HUGE_VAL };
  for (const Point2& p : points)
  {
    low = { std::min(low.x, p.x), std::min(low.y, p.y) };
    high = { std::max(high.x, p.x), std::max(high.y, p.y) };
  }
  const double snap = 1e-10 * std::max({ high.x - low.x, high.y - low.y, 1e-300 });
  // The pairs in increasing order, so that crossings are numbered by their first pair.
  for (const auto& [i, j] : MeetingPairs(geometry, threads))
  {
    const auto& a = segments[i];
    const auto& b = segments[j];
    if (a.first == b.first || a.first == b.second || a.second == b.first || a.second == b.second)
    {
      continue; // segments that share an end meet there, not in a crossing
    }
    const Segment2& s = geometry[i];
    const Segment2& t = geometry[j];
    const Point2 d = s.b - s.a;
    const Point2 e = t.b - t.a;
    const double denominator = Cross(d, e);
    if (denominator == 0.0)
    {
      continue;
    }
    const double u = Cross(t.a - s.a, e) / denominator;
    const double v = Cross(t.a - s.a, d) / denominator;
    constexpr double End = 1e-12;
    if (u < -End || u > 1.0 + End || v < -End || v > 1.0 + End)
    {
      continue;
    }
    const bool uInside = u > End && u < 1.0 - End;
    const bool vInside = v > End && v < 1.0 - End;
    if (uInside && vInside)
    {
      // One interior vertex where lines cross, however many cross there.
      const Point2 fromLow = (s.a - low) + u * d;
      const auto key = std::make_pair(std::llround(fromLow.x / snap), std::llround(fromLow.y / snap));
      const auto known = crossings.emplace(key, points.size() + crossingPoints.size());
      if (known.second)
      {
        crossingPoints.push_back(low + fromLow);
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
  }
  std::vector<std::pair<std::size_t, std::size_t>> pieces;
  pieces.reserve(segments.size());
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

/// The other half of a virtual edge piece: pieces follow the sub-edges, two half-edges each.
Id TwinOf(Id h, std::size_t boundaryHalfEdges)
{
  return (h - boundaryHalfEdges) % 2 == 0 ? h + 1 : h - 1;
}

/// The face cycles of the walk: for each half-edge, the one that follows it, its face (by
/// walk order), and that face's interior angle at its start; for each face, its first
/// half-edge.
struct Walk
{
  std::vector<Id> nextOf;
  std::vector<Id> faceOf;
  std::vector<double> angleAtStart;
  std::vector<Id> faceStart;
};

/// The interior angle at the start of half-edge `h` of a face that arrives by `before`.
double AngleAtStart(const std::vector<Point2>& at, const std::vector<HalfEdge>& halfEdges,
  std::size_t before, std::size_t h)
{
  const Point2 apex = at[halfEdges[h].from];
  return CounterClockwiseAngle(at[halfEdges[h].to] - apex, at[halfEdges[before].from] - apex);
}

/// For each half-edge, the one that follows it round its face, or None where no edge
/// leaves. Arriving at v from u, the walk leaves by the first edge clockwise from the way
/// back, among v's edges sorted by angle: every edge once, leaving or (sub-edges) arriving.
std::vector<Id> FollowingHalfEdges(const std::vector<Point2>& at, const std::vector<HalfEdge>& halfEdges,
  std::size_t boundaryHalfEdges, unsigned threads)
{
  // The half-edges at each vertex in one flat array, vertex by vertex, in half-edge order
  // (counted, then filled from the back): no allocation per vertex.
  const std::size_t vertexCount = at.size();
  std::vector<Id> first(vertexCount + 1, 0);
  for (std::size_t h = 0; h < halfEdges.size(); ++h)
  {
    ++first[halfEdges[h].from];
    if (h < boundaryHalfEdges)
    {
      ++first[halfEdges[h].to];
    }
  }
  for (std::size_t v = 1; v < vertexCount; ++v)
  {
    first[v] += first[v - 1];
  }
  first[vertexCount] = vertexCount > 0 ? first[vertexCount - 1] : 0;
  std::vector<Id> incident(first[vertexCount]);
  for (Id h = static_cast<Id>(halfEdges.size()); h-- > 0;)
  {
    incident[--first[halfEdges[h].from]] = h;
    if (h < boundaryHalfEdges)
    {
      incident[--first[halfEdges[h].to]] = h;
    }
  }

  struct Direction
  {
    Point2 toward; ///< the far end
    Id other;
    Id leave;  ///< the half-edge from the vertex along it, or None for a sub-edge arriving
    Id arrive; ///< the half-edge to the vertex along it, or None
  };
  // Each vertex on its own, on the threads: it writes the following half-edge of the
  // half-edges arriving at it only.
  std::vector<Id> following(halfEdges.size(), None);
  ForEachChunk(vertexCount, ThreadCount(threads, vertexCount, VerticesPerThread),
    [&](std::size_t, std::size_t firstVertex, std::size_t lastVertex) {
      std::vector<Direction> around; // reused for every vertex of the chunk
      for (std::size_t v = firstVertex; v < lastVertex; ++v)
      {
        around.clear();
        for (Id i = first[v]; i < first[v + 1]; ++i)
        {
          const Id h = incident[i];
          const HalfEdge& edge = halfEdges[h];
          if (edge.from == v)
          {
            const Id twin = h < boundaryHalfEdges ? None : TwinOf(h, boundaryHalfEdges);
            around.push_back({ at[edge.to], edge.to, h, twin });
          }
          else
          {
            around.push_back({ at[edge.from], edge.from, None, h });
          }
        }
        // The order of the edges around the vertex decides every turn of the walk: by exact
        // predicates, so that nearly parallel edges are never swapped by rounding.
        std::sort(around.begin(), around.end(), [&](const Direction& a, const Direction& b) {
          return CounterClockwiseBefore(at[v], a.toward, b.toward);
        });
        const std::size_t count = around.size();
        for (const Direction& arrival : around)
        {
          if (arrival.arrive == None)
          {
            continue;
          }
          const Id u = halfEdges[arrival.arrive].from;
          std::size_t index = 0;
          while (index < count &&
            !(around[index].other == u &&
              (around[index].leave == None || halfEdges[around[index].leave].to == u)))
          {
            ++index;
          }
          for (std::size_t step = 0; step < count; ++step)
          {
            index = (index + count - 1) % count;
            if (around[index].leave != None)
            {
              following[arrival.arrive] = around[index].leave;
              break;
            }
          }
        }
      }
    });
  return following;
}

Walk WalkFaces(const std::vector<Point2>& at, const std::vector<HalfEdge>& halfEdges,
  std::size_t boundaryHalfEdges, const PlaceNamer& placeName, unsigned threads)
{
  Walk walk;
  walk.nextOf = FollowingHalfEdges(at, halfEdges, boundaryHalfEdges, threads);
  walk.faceOf.assign(halfEdges.size(), None);
  walk.angleAtStart.assign(halfEdges.size(), 0.0);
  auto walkCycles = [&] {
    // Reused for every face: allocation per face is what the walk would spend its time on.
    std::vector<Id> cycle;
    std::vector<Point2> polygon;
    for (Id start = 0; start < halfEdges.size(); ++start)
    {
      if (walk.faceOf[start] != None)
      {
        continue;
      }
      const auto face = static_cast<Id>(walk.faceStart.size());
      cycle.clear();
      Id h = start;
      for (std::size_t guard = 0; guard <= halfEdges.size() && walk.faceOf[h] == None; ++guard)
      {
        walk.faceOf[h] = face;
        cycle.push_back(h);
        if (walk.nextOf[h] == None)
        {
          break;
        }
        h = walk.nextOf[h];
      }
      if (h != start || walk.nextOf[cycle.back()] != start)
      {
        const Point2 p = at[halfEdges[start].from];
        throw InputError("the virtual edges do not close into faces near " + PlaceOf(placeName, p) +
          ": a split line crosses the boundary or leaves the face");
      }
      polygon.clear();
      for (Id e : cycle)
      {
        polygon.push_back(at[halfEdges[e].from]);
      }
      if (!(TwiceSignedArea(polygon) > 0.0))
      {
        throw InputError("a walk of the virtual topology closes clockwise near " +
          PlaceOf(placeName, polygon.front()) +
          ": a hole is not joined to the outer loop, or a virtual edge leaves the face");
      }
      walk.faceStart.push_back(start);
    }
  };
  // The interior angle at each half-edge's start, from the half-edge before it: each is
  // written once where the walk closes (a half-edge with none before it, or several, makes
  // the walk throw, and the angles are not read).
  auto angles = [&](std::size_t first, std::size_t last) {
    for (std::size_t before = first; before < last; ++before)
    {
      const Id h = walk.nextOf[before];
      if (h != None)
      {
        walk.angleAtStart[h] = AngleAtStart(at, halfEdges, before, h);
      }
    }
  };
  // The walk, serial, on the calling thread beside the angles on the others: they need only
  // the following half-edges, and throw nothing (the walk's error is the one reported).
  const std::size_t threadCount = ThreadCount(threads, halfEdges.size(), VerticesPerThread);
  WorkBesideCheck(threadCount, walkCycles, [&] {
    ForEachChunk(halfEdges.size(), std::max<std::size_t>(threadCount - 1, 1),
      [&](std::size_t, std::size_t first, std::size_t last) { angles(first, last); });
  });
  return walk;
}

/// Merges neighbours whose union is convex (maximality), in rounds, as if the faces were
/// walked again after each round: in a round each face merges at most once, with faces as
/// they were at the round's start. Only convex neighbours that share one piece merge: two
/// pieces would leave a slit, and a face beside a concave bend is no better for growing.
/// A merge unlinks the piece between them from the face cycles, which is what walking
/// again would find; a round looks again only at pieces beside a face that merged in the
/// round before, since nothing else has changed. Returns which half-edges are gone.
std::vector<bool> MergeConvexNeighbours(const std::vector<Point2>& at,
  const std::vector<HalfEdge>& halfEdges, std::size_t boundaryHalfEdges, double limit, Walk& walk)
{
  const auto edgeCount = static_cast<Id>(halfEdges.size());
  std::vector<Id>& nextOf = walk.nextOf;
  std::vector<double>& angleAtStart = walk.angleAtStart;
  std::vector<Id> previousOf(edgeCount);
  for (Id h = 0; h < edgeCount; ++h)
  {
    previousOf[nextOf[h]] = h;
  }
  // Merged faces by union-find; each root knows a half-edge on its cycle.
  const auto faceCount = static_cast<Id>(walk.faceStart.size());
  std::vector<Id> parent(faceCount);
  for (Id f = 0; f < faceCount; ++f)
  {
    parent[f] = f;
  }
  auto root = [&](Id f) {
    while (parent[f] != f)
    {
      parent[f] = parent[parent[f]];
      f = parent[f];
    }
    return f;
  };
  std::vector<Id>& startOf = walk.faceStart;
  std::vector<bool> convex(faceCount, true);
  for (std::size_t h = 0; h < edgeCount; ++h)
  {
    convex[walk.faceOf[h]] = convex[walk.faceOf[h]] && angleAtStart[h] <= limit;
  }
  // Whether faces p and q share exactly one piece and no vertex but its two ends (any
  // other common vertex would pinch their union). Vertices count with multiplicity.
  std::vector<unsigned> uses(at.size(), 0);
  auto meetAtOnePiece = [&](Id p, Id q) {
    std::size_t shared = 0;
    Id h = startOf[p];
    do
    {
      ++uses[halfEdges[h].from];
      shared += h >= boundaryHalfEdges && root(walk.faceOf[TwinOf(h, boundaryHalfEdges)]) == q ? 1 : 0;
      h = nextOf[h];
    } while (h != startOf[p]);
    std::size_t common = 0;
    h = startOf[q];
    do
    {
      unsigned& count = uses[halfEdges[h].from];
      common += count > 0 ? 1 : 0;
      count -= count > 0 ? 1 : 0;
      h = nextOf[h];
    } while (h != startOf[q]);
    h = startOf[p];
    do
    {
      uses[halfEdges[h].from] = 0;
      h = nextOf[h];
    } while (h != startOf[p]);
    return shared == 1 && common == 2;
  };

  std::vector<bool> removed(edgeCount, false);
  std::vector<bool> merged(faceCount, false);
  std::vector<Id> mergedRoots;
  std::vector<Id> pieces; // to look at in this round, by their first half-edge
  for (auto h = static_cast<Id>(boundaryHalfEdges); h < edgeCount; h += 2)
  {
    pieces.push_back(h);
  }
  while (!pieces.empty())
  {
    mergedRoots.clear();
    for (Id h : pieces)
    {
      const Id twin = h + 1;
      const Id p = root(walk.faceOf[h]);
      const Id q = root(walk.faceOf[twin]);
      if (p == q || merged[p] || merged[q] || !convex[p] || !convex[q] ||
        !(angleAtStart[h] + angleAtStart[nextOf[twin]] <= limit &&
          angleAtStart[twin] + angleAtStart[nextOf[h]] <= limit) ||
        !meetAtOnePiece(p, q))
      {
        continue;
      }
      removed[h] = removed[twin] = true;
      const Id intoH = previousOf[h];
      const Id afterH = nextOf[h];
      const Id intoTwin = previousOf[twin];
      const Id afterTwin = nextOf[twin];
      nextOf[intoH] = afterTwin;
      previousOf[afterTwin] = intoH;
      nextOf[intoTwin] = afterH;
      previousOf[afterH] = intoTwin;
      angleAtStart[afterTwin] = AngleAtStart(at, halfEdges, intoH, afterTwin);
      angleAtStart[afterH] = AngleAtStart(at, halfEdges, intoTwin, afterH);
      parent[q] = p;
      startOf[p] = afterH;
      merged[p] = true;
      mergedRoots.push_back(p);
    }
    pieces.clear();
    for (Id p : mergedRoots)
    {
      merged[p] = false;
      Id h = startOf[p];
      do
      {
        if (h >= boundaryHalfEdges)
        {
          pieces.push_back(std::min(h, TwinOf(h, boundaryHalfEdges)));
        }
        h = nextOf[h];
      } while (h != startOf[p]);
    }
    std::sort(pieces.begin(), pieces.end());
    pieces.erase(std::unique(pieces.begin(), pieces.end()), pieces.end());
  }
  return removed;
}

} // namespace

VirtualTopologyResult BuildVirtualFaces(std::vector<Point2> points,
  const std::vector<std::vector<std::size_t>>& loops,
  const std::vector<std::vector<std::size_t>>& virtualEdges, double cornerAngle,
  double convexTolerance, const ItemNamer& namer, const PlaceNamer& placeName,
  const ProgressCallback& progress, unsigned threads)
{
  auto edgeName = [&](std::size_t e) { return NameOf(namer, "virtual edge", e); };
  VirtualTopologyResult result;
  std::size_t boundaryHalfEdges = 0;
  for (const std::vector<std::size_t>& loop : loops)
  {
    boundaryHalfEdges += loop.size();
  }
  std::vector<HalfEdge> halfEdges;
  {
    // Scoped, as are the other large temporaries: memory freed early is memory reused,
    // not fresh pages to fault in.
    std::size_t segmentCount = 0;
    for (const std::vector<std::size_t>& edge : virtualEdges)
    {
      segmentCount += std::max<std::size_t>(edge.size(), 1) - 1;
    }
    std::vector<std::pair<std::size_t, std::size_t>> segments;
    segments.reserve(segmentCount);
    for (const std::vector<std::size_t>& edge : virtualEdges)
    {
      for (std::size_t k = 0; k + 1 < edge.size(); ++k)
      {
        segments.emplace_back(edge[k], edge[k + 1]);
      }
    }
    std::vector<Point2> crossingPoints;
    ReportProgress(progress, 0.1);
    const auto pieces = SplitAtCrossings(points, segments, crossingPoints, threads);
    ReportProgress(progress, 0.3);
    const std::size_t halfEdgeCount = boundaryHalfEdges + 2 * pieces.size();
    if (points.size() + crossingPoints.size() >= None || halfEdgeCount >= None)
    {
      throw InputError("the face has " + std::to_string(points.size() + crossingPoints.size()) + " points and " +
        std::to_string(halfEdgeCount) + " half-edges; the virtual topology takes at most " + std::to_string(None - 1) +
        " of each: split the face");
    }
    result.interiorVertexCount = crossingPoints.size();
    points.reserve(points.size() + crossingPoints.size()); // exactly: insert would double it
    points.insert(points.end(), crossingPoints.begin(), crossingPoints.end());
    result.points = std::move(points);
    halfEdges.reserve(halfEdgeCount);
    // Sub-edges: once, in loop order, which keeps the face on their left.
    for (const std::vector<std::size_t>& loop : loops)
    {
      for (std::size_t k = 0; k < loop.size(); ++k)
      {
        halfEdges.push_back({ static_cast<Id>(loop[k]), static_cast<Id>(loop[(k + 1) % loop.size()]) });
      }
    }
    for (const auto& piece : pieces)
    {
      // Virtual edges: once from each side.
      const auto a = static_cast<Id>(piece.first);
      const auto b = static_cast<Id>(piece.second);
      halfEdges.push_back({ a, b });
      halfEdges.push_back({ b, a });
    }
  }

  ReportProgress(progress, 0.4);
  const std::vector<Point2>& at = result.points;
  // An end of a virtual edge that nothing else meets dangles. The meetings are counted up
  // to 2 only, in a byte per vertex: a count per vertex of 8 bytes missed the cache.
  {
    std::vector<std::uint8_t> meetings(at.size(), 0);
    auto meet = [&](std::size_t v) { meetings[v] += meetings[v] < 2 ? 1 : 0; };
    for (const HalfEdge& h : halfEdges)
    {
      meet(h.from);
    }
    for (const std::vector<std::size_t>& loop : loops)
    {
      for (std::size_t v : loop)
      {
        meet(v);
      }
    }
    for (std::size_t e = 0; e < virtualEdges.size(); ++e)
    {
      for (std::size_t v : { virtualEdges[e].front(), virtualEdges[e].back() })
      {
        if (meetings[v] < 2)
        {
          throw InputError(edgeName(e) + " dangles at " + PlaceOf(placeName, at[v]) +
            ": its end is on neither a loop nor another virtual edge");
        }
      }
    }
  }

  Walk walk = WalkFaces(at, halfEdges, boundaryHalfEdges, placeName, threads);
  ReportProgress(progress, 0.6);
  const std::vector<bool> removed =
    MergeConvexNeighbours(at, halfEdges, boundaryHalfEdges, 180.0 + convexTolerance, walk);
  ReportProgress(progress, 0.8);
  // The faces of the walk before the merges are done with: freed before the merged faces
  // are written out (at 10^6 vertices this is stage 3's peak). Each merge removed two
  // half-edges and one face.
  const std::size_t mergedFaces =
    walk.faceStart.size() - static_cast<std::size_t>(std::count(removed.begin(), removed.end(), true)) / 2;
  Release(walk.faceOf);
  Release(walk.faceStart);

  // The merged faces in walk order: each from its first half-edge, as a walk would find them.
  std::vector<bool> traced(halfEdges.size(), false);
  std::vector<Point2> polygon;
  std::vector<std::size_t> vertices; // reused: each face's is then allocated once, at its size
  result.faces.reserve(mergedFaces);
  for (std::size_t start = 0; start < halfEdges.size(); ++start)
  {
    if (removed[start] || traced[start])
    {
      continue;
    }
    VirtualFace face;
    std::size_t h = start;
    vertices.clear();
    polygon.clear();
    do
    {
      traced[h] = true;
      vertices.push_back(halfEdges[h].from);
      polygon.push_back(at[halfEdges[h].from]);
      // The interior angle, as the walk and the merges left it for this cycle.
      const double phi = walk.angleAtStart[h];
      face.maxInteriorAngle = std::max(face.maxInteriorAngle, phi);
      face.convex = face.convex && phi <= 180.0 + convexTolerance;
      face.logicalSides += std::fabs(180.0 - phi) > cornerAngle ? 1 : 0;
      h = walk.nextOf[h];
    } while (h != start);
    face.vertices.assign(vertices.begin(), vertices.end());
    face.area = 0.5 * TwiceSignedArea(polygon);
    result.faces.push_back(std::move(face));
  }
  ReportProgress(progress, 1.0);
  return result;
}

} // namespace ags
