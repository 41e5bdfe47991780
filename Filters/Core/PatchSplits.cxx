// SPDX-License-Identifier: GPL-3.0-or-later
#include "PatchSplits.h"

#include "NotchDiagram.h"
#include "SegmentGrid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>

namespace ags
{
namespace
{

constexpr double StraightTolerance = 0.5; ///< degrees: a point turning less runs straight on
/// The shortest cut across a thin reflex vertex, as a fraction of the widest.
constexpr double ThinnestCutAcross = 0.05;
/// Straight points in a row that a bend may hold (the nodes on one facet of a faceted arc).
constexpr std::size_t MostStraightInABend = 8;

double InteriorAngle(const std::vector<Point2>& points, const std::vector<std::size_t>& cycle, std::size_t i)
{
  const std::size_t n = cycle.size();
  const Point2 here = points[cycle[i]];
  return CounterClockwiseAngle(points[cycle[(i + 1) % n]] - here, points[cycle[(i + n - 1) % n]] - here);
}

/// The direction from point i of the cycle that halves its interior angle.
Point2 Bisector(const std::vector<Point2>& points, const std::vector<std::size_t>& cycle, std::size_t i)
{
  const Point2 next = points[cycle[(i + 1) % cycle.size()]] - points[cycle[i]];
  return Rotated(next, 0.5 * InteriorAngle(points, cycle, i) * Pi / 180.0);
}

/// The centre of the circle through three points, unless they are (nearly) collinear.
std::optional<Point2> Circumcentre(Point2 a, Point2 b, Point2 c)
{
  const Point2 ab = b - a;
  const Point2 ac = c - a;
  const double twice = 2.0 * Cross(ab, ac);
  if (std::fabs(twice) <= 1e-9 * Dot(ab, ab) + 1e-9 * Dot(ac, ac))
  {
    return std::nullopt;
  }
  const double ab2 = Dot(ab, ab);
  const double ac2 = Dot(ac, ac);
  return a + Point2{ (ac.y * ab2 - ab.y * ac2) / twice, (ab.x * ac2 - ac.x * ab2) / twice };
}

/// The direction perpendicular to a radius that runs the way of `along`.
Point2 TangentAlong(Point2 radius, Point2 along)
{
  const Point2 tangent{ -radius.y, radius.x };
  return Dot(tangent, along) >= 0.0 ? tangent : -1.0 * tangent;
}

enum class BendSide
{
  Concave, ///< away from the face
  Convex   ///< towards it
};

struct Bend
{
  std::size_t cycle = 0;
  std::size_t middle = 0;  ///< position in the cycle of the point that becomes a vertex
  Point2 before;           ///< direction of the boundary entering the bend
  Point2 after;            ///< direction of the boundary leaving it
};

/// How far the boundary turns away from the face at point i of the cycle (concave bends),
/// or towards it (convex ones), in degrees.
double TurnAt(const PatchSplit& split, const std::vector<std::size_t>& cycle, std::size_t i, BendSide side)
{
  const double angle = InteriorAngle(split.points, cycle, i);
  return side == BendSide::Concave ? angle - 180.0 : 180.0 - angle;
}

/// The first bend of the cycles to `side` that turns by at least `minimumTurn`.
std::optional<Bend> FindBend(const PatchSplit& split, double minimumTurn, BendSide side)
{
  for (std::size_t c = 0; c < split.cycles.size(); ++c)
  {
    const std::vector<std::size_t>& cycle = split.cycles[c];
    const std::size_t n = cycle.size();
    std::size_t start = 0;
    while (start < n && !split.vertexHint[cycle[start]])
    {
      ++start;
    }
    if (start == n)
    {
      continue; // no vertex: a smooth loop, which the topology gives vertices of its own
    }
    // Runs of non-vertex points turning to `side`, walking from a vertex.
    for (std::size_t k = 1; k <= n; ++k)
    {
      std::size_t first = (start + k) % n;
      if (split.vertexHint[cycle[first]] || TurnAt(split, cycle, first, side) <= StraightTolerance)
      {
        continue;
      }
      // A faceted arc finer than its facets has straight points inside its bend (nodes on
      // one facet): a few of them in a row do not end the run, a point turning the other
      // way or a longer straight stretch does; the run ends at its last turning point.
      double turn = 0.0;
      std::size_t length = 0;
      std::size_t straightInARow = 0;
      for (std::size_t i = first, walked = 0; !split.vertexHint[cycle[i]]; i = (i + 1) % n, ++walked)
      {
        const double turnHere = TurnAt(split, cycle, i, side);
        if (turnHere < -StraightTolerance || (turnHere <= StraightTolerance && ++straightInARow > MostStraightInABend))
        {
          break;
        }
        if (turnHere > StraightTolerance)
        {
          turn += turnHere;
          straightInARow = 0;
          length = walked + 1;
        }
      }
      if (turn >= minimumTurn)
      {
        double walked = 0.0;
        std::size_t middle = first;
        for (std::size_t step = 0; step < length; ++step)
        {
          const std::size_t i = (first + step) % n;
          walked += TurnAt(split, cycle, i, side);
          middle = i;
          if (walked >= 0.5 * turn)
          {
            break;
          }
        }
        // The bend's tangents at its ends: its first and last chords where they run along
        // the straight boundary beside it; on an arc that runs on to the bend's vertices
        // (a quarter of a hole), the tangents of the circle through its ends and middle,
        // since a chord of a faceted arc would tilt the rays.
        const std::size_t start = (first + n - 1) % n;
        const std::size_t last = (first + length - 1) % n;
        const std::size_t end = (first + length) % n;
        Bend bend;
        bend.cycle = c;
        bend.middle = middle;
        bend.before = split.points[cycle[first]] - split.points[cycle[start]];
        bend.after = split.points[cycle[end]] - split.points[cycle[last]];
        const std::optional<Point2> centre = Circumcentre(
          split.points[cycle[start]], split.points[cycle[middle]], split.points[cycle[end]]);
        // The arc runs on to the vertices at both ends when the boundary turns there (a
        // corner): then the first and last chords are the arc's own.
        if (centre && split.vertexHint[cycle[start]] && split.vertexHint[cycle[end]])
        {
          bend.before = TangentAlong(split.points[cycle[start]] - *centre, bend.before);
          bend.after = TangentAlong(split.points[cycle[end]] - *centre, bend.after);
        }
        return bend;
      }
      k += length; // past this run
    }
  }
  return std::nullopt;
}

/// Where the ray from the cycle's point at `from` along `direction` first meets the
/// cycle: the segment (its start's position) and the parameter along it.
std::optional<std::pair<std::size_t, double>> FirstHit(
  const PatchSplit& split, const std::vector<std::size_t>& cycle, std::size_t from, Point2 direction)
{
  const std::size_t n = cycle.size();
  const Point2 origin = split.points[cycle[from]];
  std::optional<std::pair<std::size_t, double>> best;
  double bestDistance = 0.0;
  for (std::size_t k = 0; k < n; ++k)
  {
    if (k == from || (k + 1) % n == from)
    {
      continue; // the segments at the ray's own start
    }
    const Point2 a = split.points[cycle[k]];
    const Point2 b = split.points[cycle[(k + 1) % n]];
    const Point2 along = b - a;
    const double denominator = Cross(direction, along);
    if (denominator == 0.0)
    {
      continue;
    }
    const double distance = Cross(a - origin, along) / denominator; // along the ray
    const double t = Cross(a - origin, direction) / denominator;     // along the segment
    if (distance > 0.0 && t >= 0.0 && t <= 1.0 && (!best || distance < bestDistance))
    {
      best = std::make_pair(k, t);
      bestDistance = distance;
    }
  }
  return best;
}

/// Whether direction d leaves the cycle's point at position i into the face.
bool IntoFace(const PatchSplit& split, const std::vector<std::size_t>& cycle, std::size_t i, Point2 d)
{
  const std::size_t n = cycle.size();
  const Point2 here = split.points[cycle[i]];
  const Point2 next = split.points[cycle[(i + 1) % n]] - here;
  const Point2 previous = split.points[cycle[(i + n - 1) % n]] - here;
  const double wedge = CounterClockwiseAngle(next, previous);
  const double toRay = CounterClockwiseAngle(next, d);
  return toRay > 1e-6 && toRay < wedge - 1e-6;
}

/// Where a and b are consecutive in the cycle: the position of the first of them, or n.
std::size_t SegmentIn(const std::vector<std::size_t>& cycle, std::size_t a, std::size_t b)
{
  const std::size_t n = cycle.size();
  for (std::size_t k = 0; k < n; ++k)
  {
    const std::size_t u = cycle[k];
    const std::size_t v = cycle[(k + 1) % n];
    if ((u == a && v == b) || (u == b && v == a))
    {
      return k;
    }
  }
  return n;
}

/// Puts point p into every cycle between a and b, where they are consecutive.
void InsertBetween(PatchSplit& split, std::size_t a, std::size_t b, std::size_t p)
{
  for (std::vector<std::size_t>& cycle : split.cycles)
  {
    const std::size_t k = SegmentIn(cycle, a, b);
    if (k < cycle.size())
    {
      cycle.insert(cycle.begin() + static_cast<std::ptrdiff_t>(k) + 1, p);
    }
  }
}

/// Whether `line` meets (crosses or touches, exactly) a segment of the cycle that `skip`
/// does not pass over: skip(a, b) for the segment from point a to point b.
template <class Skip>
bool LineMeetsCycle(const PatchSplit& split, const std::vector<std::size_t>& cycle, Segment2 line, Skip skip)
{
  for (std::size_t k = 0; k < cycle.size(); ++k)
  {
    const std::size_t a = cycle[k];
    const std::size_t b = cycle[(k + 1) % cycle.size()];
    if (!skip(a, b) && SegmentsMeet(line, { split.points[a], split.points[b] }))
    {
      return true;
    }
  }
  return false;
}

/// Whether the segment from point p to point q of the cycle meets a segment of it that
/// has neither end (crosses or touches the boundary elsewhere).
bool MeetsCycle(const PatchSplit& split, const std::vector<std::size_t>& cycle, std::size_t p, std::size_t q)
{
  return LineMeetsCycle(split, cycle, { split.points[p], split.points[q] },
    [&](std::size_t a, std::size_t b) { return a == p || a == q || b == p || b == q; });
}

/// Cuts cycle c in two along the straight line between its points `vertex` and `target`:
/// the part from `vertex` on to `target` in its place, the other added. Returns false where
/// the two are not both in it or are neighbours in it.
bool SplitCycleAt(PatchSplit& split, std::size_t c, std::size_t vertex, std::size_t target)
{
  const std::vector<std::size_t>& cut = split.cycles[c];
  const std::size_t m = cut.size();
  const std::size_t i = static_cast<std::size_t>(std::find(cut.begin(), cut.end(), vertex) - cut.begin());
  const std::size_t j = static_cast<std::size_t>(std::find(cut.begin(), cut.end(), target) - cut.begin());
  if (i == m || j == m || (i + 1) % m == j || (j + 1) % m == i)
  {
    return false;
  }
  std::vector<std::size_t> first;
  std::vector<std::size_t> second;
  for (std::size_t k = i;; k = (k + 1) % m)
  {
    first.push_back(cut[k]);
    if (k == j)
    {
      break;
    }
  }
  for (std::size_t k = j;; k = (k + 1) % m)
  {
    second.push_back(cut[k]);
    if (k == i)
    {
      break;
    }
  }
  const std::size_t origin = split.origin[c];
  split.cycles[c] = std::move(first);
  split.cycles.push_back(std::move(second));
  split.origin.push_back(origin);
  return true;
}

/// Whether a cut may end on a segment between its face and another: the other face then
/// gets the cut's end as a vertex.
enum class EndsBetweenFaces
{
  Allowed,
  Refused
};

/// Casts the ray from point `vertex` along `direction` in whichever cycle it enters, and
/// cuts that cycle in two along it. Returns false where it meets no boundary far enough,
/// or where it would end between faces and `between` refuses that.
bool Cut(PatchSplit& split, std::size_t vertex, Point2 direction, double snapDistance,
  EndsBetweenFaces between = EndsBetweenFaces::Allowed)
{
  for (std::size_t c = 0; c < split.cycles.size(); ++c)
  {
    std::vector<std::size_t>& cycle = split.cycles[c];
    const auto at = std::find(cycle.begin(), cycle.end(), vertex);
    if (at == cycle.end())
    {
      continue;
    }
    const std::size_t from = static_cast<std::size_t>(at - cycle.begin());
    if (!IntoFace(split, cycle, from, direction))
    {
      continue;
    }
    const auto hit = FirstHit(split, cycle, from, direction);
    if (!hit)
    {
      return false;
    }
    const std::size_t n = cycle.size();
    const std::size_t a = cycle[hit->first];
    const std::size_t b = cycle[(hit->first + 1) % n];
    const Point2 where = split.points[a] + hit->second * (split.points[b] - split.points[a]);
    if (Length(where - split.points[vertex]) < 2.0 * snapDistance)
    {
      return false; // the bend's corner block would be a sliver
    }
    // A vertex near the hit takes the ray (no sliver beside it), the nearest first; a plain
    // boundary node only where the ray meets it, since moving the end would tilt the ray.
    // The snap tilts it even so: a ray that ran close along the boundary can then cross it,
    // and the part beside it would cross itself (its quads folded). A vertex whose line
    // meets the boundary elsewhere does not take it; where none near does, there is no cut,
    // as for a sliver.
    std::vector<std::pair<double, std::size_t>> near;
    for (std::size_t p : cycle)
    {
      const double distance = Length(where - split.points[p]);
      if (p != vertex && distance <= (split.vertexHint[p] ? snapDistance : 1e-9 * snapDistance))
      {
        near.emplace_back(distance, p);
      }
    }
    std::sort(near.begin(), near.end());
    const std::size_t added = split.points.size();
    std::size_t target = added;
    for (const auto& [distance, p] : near)
    {
      if (!MeetsCycle(split, cycle, vertex, p))
      {
        target = p;
        break;
      }
    }
    if (target == added && !near.empty())
    {
      return false;
    }
    // Refused, the end must not give another face a vertex: a new point on a segment it
    // shares, or a plain point of its boundary.
    const bool givesAnotherFaceAVertex = std::any_of(split.cycles.begin(), split.cycles.end(),
      [&](const std::vector<std::size_t>& other) {
        return &other != &cycle &&
          (target == added ? SegmentIn(other, a, b) < other.size()
                           : !split.vertexHint[target] &&
               std::find(other.begin(), other.end(), target) != other.end());
      });
    if (between == EndsBetweenFaces::Refused && givesAnotherFaceAVertex)
    {
      return false;
    }
    if (target == added)
    {
      split.points.push_back(where);
      split.vertexHint.push_back(true);
      InsertBetween(split, a, b, target);
    }
    split.vertexHint[target] = true;
    // (the ray may have run along a segment at the vertex)
    return SplitCycleAt(split, c, vertex, target);
  }
  return false;
}

/// The centroid of the cycle's area, from its first point (faces far from their frame's
/// origin keep their digits).
Point2 AreaCentroid(const std::vector<Point2>& points, const std::vector<std::size_t>& cycle)
{
  const Point2 origin = points[cycle[0]];
  double twiceArea = 0.0;
  Point2 sum;
  for (std::size_t k = 1; k + 1 < cycle.size(); ++k)
  {
    const Point2 a = points[cycle[k]] - origin;
    const Point2 b = points[cycle[k + 1]] - origin;
    const double twice = Cross(a, b);
    twiceArea += twice;
    sum = sum + (twice / 3.0) * (a + b);
  }
  return origin + (1.0 / twiceArea) * sum;
}

/// Whether p lies inside the cycle (crossing number).
bool Inside(const std::vector<Point2>& points, const std::vector<std::size_t>& cycle, Point2 p)
{
  bool inside = false;
  for (std::size_t k = 0; k < cycle.size(); ++k)
  {
    const Point2 a = points[cycle[k]];
    const Point2 b = points[cycle[(k + 1) % cycle.size()]];
    if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y))
    {
      inside = !inside;
    }
  }
  return inside;
}

/// Four positions in the cycle for an O-grid's boundary corners: its corners (at most two)
/// and points between them, spread by arclength.
std::vector<std::size_t> OGridCorners(
  const std::vector<Point2>& points, const std::vector<std::size_t>& cycle, const std::vector<std::size_t>& corners)
{
  const std::size_t n = cycle.size();
  const std::size_t start = corners.empty() ? 0 : corners[0];
  std::vector<double> at(n + 1, 0.0); // arclength from `start`
  for (std::size_t k = 0; k < n; ++k)
  {
    at[k + 1] = at[k] + Length(points[cycle[(start + k + 1) % n]] - points[cycle[(start + k) % n]]);
  }
  auto nearest = [&](double s) {
    std::size_t best = 0;
    for (std::size_t k = 1; k < n; ++k)
    {
      best = std::fabs(at[k] - s) < std::fabs(at[best] - s) ? k : best;
    }
    return best;
  };
  std::vector<std::size_t> offsets; // from `start`
  if (corners.size() == 2)
  {
    const std::size_t second = (corners[1] + n - start) % n;
    offsets = { 0, nearest(0.5 * at[second]), second, nearest(0.5 * (at[second] + at[n])) };
  }
  else if (corners.size() == 1)
  {
    for (int quarter = 0; quarter < 4; ++quarter)
    {
      offsets.push_back(nearest(0.25 * quarter * at[n]));
    }
  }
  else
  {
    // No corner: the quarter points, turned to where the quadrilateral through them has
    // the largest smallest angle (on an oval, a rectangle along its axes, not a diamond).
    constexpr int Turns = 16;
    double bestAngle = -1.0;
    for (int turn = 0; turn < Turns; ++turn)
    {
      std::vector<std::size_t> candidate;
      for (int quarter = 0; quarter < 4; ++quarter)
      {
        candidate.push_back(nearest((0.25 * quarter + 0.25 * turn / Turns) * at[n]));
      }
      double smallest = 180.0;
      for (std::size_t k = 0; k < 4; ++k)
      {
        const Point2 here = points[cycle[(start + candidate[k]) % n]];
        smallest = std::min(smallest, CounterClockwiseAngle(points[cycle[(start + candidate[(k + 1) % 4]) % n]] - here,
          points[cycle[(start + candidate[(k + 3) % 4]) % n]] - here));
      }
      if (smallest > bestAngle)
      {
        bestAngle = smallest;
        offsets = candidate;
      }
    }
  }
  std::vector<std::size_t> result;
  for (std::size_t offset : offsets)
  {
    result.push_back((start + offset) % n);
  }
  return result;
}

/// Splits cycle c if it is a right triangle with long enough legs (SplitRightTriangles);
/// returns whether it was cut, its first part then in its place.
bool SplitRightTriangle(PatchSplit& split, std::size_t c, double cornerAngle, double rightTolerance,
  double minimumLeg, double snapDistance)
{
  const std::vector<std::size_t>& cycle = split.cycles[c];
  const std::size_t n = cycle.size();
  std::vector<std::size_t> corners;
  bool straight = true;
  for (std::size_t i = 0; i < n && straight; ++i)
  {
    const double angle = InteriorAngle(split.points, cycle, i);
    if (split.vertexHint[cycle[i]] && angle < cornerAngle)
    {
      corners.push_back(i);
    }
    else
    {
      straight = std::fabs(angle - 180.0) <= StraightTolerance;
    }
  }
  if (!straight || corners.size() != 3)
  {
    return false;
  }
  std::size_t right = 3;
  for (std::size_t k = 0; k < 3; ++k)
  {
    if (std::fabs(InteriorAngle(split.points, cycle, corners[k]) - 90.0) <= rightTolerance)
    {
      right = right == 3 ? k : 4; // two near-right corners: neither is taken
    }
  }
  if (right >= 3)
  {
    return false;
  }
  const Point2 corner = split.points[cycle[corners[right]]];
  const std::size_t after = corners[(right + 1) % 3];
  const std::size_t before = corners[(right + 2) % 3];
  const Point2 legAfter = split.points[cycle[after]] - corner;
  const Point2 legBefore = split.points[cycle[before]] - corner;
  if (Length(legAfter) < minimumLeg || Length(legBefore) < minimumLeg)
  {
    return false;
  }
  // The long side's middle by arclength (on the boundary, which may bend by a little at
  // each point): a point of it within snapDistance, or one inserted.
  double sideLength = 0.0;
  for (std::size_t k = after; k != before; k = (k + 1) % n)
  {
    sideLength += Length(split.points[cycle[(k + 1) % n]] - split.points[cycle[k]]);
  }
  std::size_t segment = after;
  Point2 middle = split.points[cycle[after]];
  for (double walked = 0.0;; segment = (segment + 1) % n)
  {
    const Point2 a = split.points[cycle[segment]];
    const Point2 b = split.points[cycle[(segment + 1) % n]];
    const double length = Length(b - a);
    if (walked + length >= 0.5 * sideLength || (segment + 1) % n == before)
    {
      const double t = length > 0.0 ? std::clamp((0.5 * sideLength - walked) / length, 0.0, 1.0) : 0.0;
      middle = a + t * (b - a);
      break;
    }
    walked += length;
  }
  std::size_t nearest = cycle[after];
  for (std::size_t k = after; k != before; k = (k + 1) % n)
  {
    if (Length(split.points[cycle[(k + 1) % n]] - middle) < Length(split.points[nearest] - middle))
    {
      nearest = cycle[(k + 1) % n];
    }
  }
  std::size_t from = nearest;
  if (Length(split.points[nearest] - middle) > snapDistance)
  {
    from = split.points.size();
    split.points.push_back(middle);
    split.vertexHint.push_back(true);
    InsertBetween(split, cycle[segment], cycle[(segment + 1) % n], from);
  }
  split.vertexHint[from] = true;
  // Square to each leg, to its foot.
  const Point2 start = split.points[from];
  bool cut = false;
  for (const Point2 leg : { legAfter, legBefore })
  {
    const Point2 foot = corner + (Dot(start - corner, leg) / Dot(leg, leg)) * leg;
    cut = Cut(split, from, foot - start, snapDistance) || cut;
  }
  return cut;
}

/// The end of a cut from a reflex vertex: a point of its cycle, or the vertex's foot on a
/// segment of it (from `point` to `segmentEnd`), with eqn (5)'s factor.
struct ReflexCutEnd
{
  std::size_t point;
  bool foot;
  std::size_t segmentEnd;
  Point2 where;
  double factor;
};

/// The ends of straight cuts from the reflex vertex at position i of cycle c that leave it
/// at most `largestAngle` degrees on both sides, into the face at both ends: its feet on the
/// cycle's segments (the paper's notch projections) and the cycle's points, in cycle order.
/// Whether the face sees them (SeesCutEnd) is left to the caller.
std::vector<ReflexCutEnd> ReflexCutEnds(
  const PatchSplit& split, std::size_t c, std::size_t i, double largestAngle)
{
  const std::vector<std::size_t>& cycle = split.cycles[c];
  const std::size_t n = cycle.size();
  const Point2 v = split.points[cycle[i]];
  const Point2 next = split.points[cycle[(i + 1) % n]] - v;
  const Point2 previous = split.points[cycle[(i + n - 1) % n]] - v;
  const double angle = CounterClockwiseAngle(next, previous);
  auto resolves = [&](Point2 d) {
    const double turn = CounterClockwiseAngle(next, d);
    return Length(d) > 0.0 && turn >= angle - largestAngle && turn <= largestAngle;
  };
  Point2 low = v;
  Point2 high = v;
  for (std::size_t p : cycle)
  {
    low = { std::min(low.x, split.points[p].x), std::min(low.y, split.points[p].y) };
    high = { std::max(high.x, split.points[p].x), std::max(high.y, split.points[p].y) };
  }
  const double characteristicLength = Length(high - low);
  auto factor = [&](Point2 end, Point2 endEdge, Point2 otherEndEdge) {
    const NotchDiagramOptions weights;
    return SplitLineFactor(v, end, { next, previous }, { endEdge, otherEndEdge }, weights.angleWeight,
      weights.lengthWeight, characteristicLength);
  };
  std::vector<ReflexCutEnd> ends;
  for (std::size_t k = 0; k < n; ++k)
  {
    if (k == i || (k + 1) % n == i)
    {
      continue; // the starts of the vertex's own segments: itself and the point before it
    }
    const std::size_t a = cycle[k];
    const std::size_t b = cycle[(k + 1) % n];
    const Point2 here = split.points[a];
    const Point2 after = split.points[b] - here;
    const Point2 before = split.points[cycle[(k + n - 1) % n]] - here;
    // A line to the point arrives from inside the face there (it may not pass through the
    // point's outside onto a segment at it, which MeetsCycle passes over).
    if ((i + 1) % n != k && resolves(here - v) && IntoFace(split, cycle, k, v - here))
    {
      ends.push_back({ a, false, a, here, factor(here, after, before) });
    }
    const double t = Dot(v - here, after) / Dot(after, after);
    const Point2 foot = here + t * after;
    // Strictly inside the segment (its ends are points above), on its inner side.
    if (t > 1e-9 && t < 1.0 - 1e-9 && Cross(after, v - here) > 0.0 && resolves(foot - v))
    {
      ends.push_back({ a, true, b, foot, factor(foot, after, -1.0 * after) });
    }
  }
  return ends;
}

/// Whether the cut from point `vertex` of cycle c to `end` stays inside the face: it meets
/// no segment of the cycle but those at its ends (exactly).
bool SeesCutEnd(const PatchSplit& split, std::size_t c, std::size_t vertex, const ReflexCutEnd& end)
{
  const std::vector<std::size_t>& cycle = split.cycles[c];
  if (!end.foot)
  {
    return !MeetsCycle(split, cycle, vertex, end.point);
  }
  const Segment2 line{ split.points[vertex], end.where };
  return !LineMeetsCycle(split, cycle, line, [&](std::size_t p, std::size_t q) {
    return p == vertex || q == vertex || (p == end.point && q == end.segmentEnd);
  });
}

/// Cuts cycle c at its reflex vertex at position i (SplitReflexVertices); returns the cut's
/// eqn (5) factor (infinite for the sector's middle), nothing where it was not cut.
std::optional<double> CutReflexVertex(PatchSplit& split, std::size_t c, std::size_t i, double largestAngle,
  double resolvedAngle, double snapDistance)
{
  const std::size_t vertex = split.cycles[c][i];
  // Convex parts within resolvedAngle where a cut leaves them, else within largestAngle:
  // the first end the face sees by eqn (5) (ties in cycle order). Visibility costs a pass
  // over the cycle, so it is tested in that order, not for every end.
  std::vector<ReflexCutEnd> ends;
  std::optional<ReflexCutEnd> best;
  for (const double within : { resolvedAngle, largestAngle })
  {
    ends = ReflexCutEnds(split, c, i, within);
    std::vector<std::size_t> ranked(ends.size());
    std::iota(ranked.begin(), ranked.end(), std::size_t{ 0 });
    std::stable_sort(ranked.begin(), ranked.end(),
      [&](std::size_t x, std::size_t y) { return ends[x].factor < ends[y].factor; });
    const auto seen = std::find_if(
      ranked.begin(), ranked.end(), [&](std::size_t e) { return SeesCutEnd(split, c, vertex, ends[e]); });
    if (seen != ranked.end())
    {
      best = ends[*seen];
      break;
    }
  }
  if (!best)
  {
    // Nothing seen in the sector that resolves it: its middle, to whatever it meets.
    if (!Cut(split, vertex, Bisector(split.points, split.cycles[c], i), snapDistance))
    {
      return std::nullopt;
    }
    return std::numeric_limits<double>::infinity();
  }
  // A point near the foot that the face sees takes the cut (no sliver beside it), the
  // nearest first.
  if (best->foot)
  {
    const Point2 foot = best->where;
    double nearest = snapDistance;
    for (const ReflexCutEnd& end : ends)
    {
      const double distance = Length(end.where - foot);
      if (!end.foot && distance <= nearest && SeesCutEnd(split, c, vertex, end))
      {
        nearest = distance;
        best = end;
      }
    }
  }
  std::size_t target = best->point;
  if (best->foot)
  {
    target = split.points.size();
    split.points.push_back(best->where);
    split.vertexHint.push_back(true);
    InsertBetween(split, best->point, best->segmentEnd, target);
  }
  split.vertexHint[target] = true;
  if (!SplitCycleAt(split, c, vertex, target))
  {
    return std::nullopt;
  }
  return best->factor;
}

/// Whether the cycle visits a point twice (a bridge walked both ways): no simple polygon,
/// which the mesher refuses.
bool VisitsAPointTwice(std::vector<std::size_t> cycle)
{
  std::sort(cycle.begin(), cycle.end());
  return std::adjacent_find(cycle.begin(), cycle.end()) != cycle.end();
}

} // namespace

std::size_t SplitRoundFaces(
  PatchSplit& split, double cornerAngle, double sharpestCorner, SharpRoundFaces sharpOnes)
{
  std::size_t sharpCount = 0;
  const std::size_t count = split.cycles.size();
  for (std::size_t c = 0; c < count; ++c)
  {
    const std::vector<std::size_t> cycle = split.cycles[c];
    const std::size_t n = cycle.size();
    std::vector<std::size_t> corners;
    bool sharp = false;
    for (std::size_t i = 0; i < n; ++i)
    {
      const double angle = InteriorAngle(split.points, cycle, i);
      if (split.vertexHint[cycle[i]] && angle < cornerAngle)
      {
        corners.push_back(i);
        sharp = sharp || angle < sharpestCorner;
      }
    }
    constexpr std::size_t FewestPoints = 8; // fewer: too coarse a loop for a ring of maps
    if (corners.size() >= 3 || n < FewestPoints)
    {
      continue;
    }
    sharpCount += sharp ? 1 : 0;
    if (sharp && sharpOnes == SharpRoundFaces::Left)
    {
      continue;
    }
    const std::vector<std::size_t> at = OGridCorners(split.points, cycle, corners);
    // Four distinct points, in the cycle's order.
    bool ordered = true;
    for (std::size_t k = 0; k < 4; ++k)
    {
      const std::size_t step = (at[(k + 1) % 4] + n - at[k]) % n;
      ordered = ordered && step > 0 && (k < 3 || step + (at[3] + n - at[0]) % n == n);
    }
    if (!ordered)
    {
      continue;
    }
    const Point2 centre = AreaCentroid(split.points, cycle);
    std::vector<std::size_t> inner;
    bool inside = true;
    for (std::size_t k = 0; k < 4; ++k)
    {
      const Point2 q = centre + 0.5 * (split.points[cycle[at[k]]] - centre);
      inside = inside && Inside(split.points, cycle, q);
      inner.push_back(split.points.size());
      split.points.push_back(q);
    }
    if (!inside)
    {
      split.points.resize(split.points.size() - 4);
      continue;
    }
    split.vertexHint.resize(split.points.size(), true);
    for (std::size_t k : at)
    {
      split.vertexHint[cycle[k]] = true;
    }
    split.cycles[c] = inner;
    for (std::size_t k = 0; k < 4; ++k)
    {
      std::vector<std::size_t> ring;
      for (std::size_t i = at[k];; i = (i + 1) % n)
      {
        ring.push_back(cycle[i]);
        if (i == at[(k + 1) % 4])
        {
          break;
        }
      }
      ring.push_back(inner[(k + 1) % 4]);
      ring.push_back(inner[k]);
      split.cycles.push_back(std::move(ring));
      split.origin.push_back(split.origin[c]);
    }
  }
  return sharpCount;
}

PatchSplit SplitConcaveBends(std::vector<Point2> points, std::vector<bool> vertexHint,
  std::vector<std::vector<std::size_t>> cycles, double minimumTurn, double snapDistance)
{
  PatchSplit split;
  split.points = std::move(points);
  split.vertexHint = std::move(vertexHint);
  split.vertexHint.resize(split.points.size(), false);
  split.cycles = std::move(cycles);
  split.origin.resize(split.cycles.size());
  for (std::size_t c = 0; c < split.origin.size(); ++c)
  {
    split.origin[c] = c;
  }
  while (const std::optional<Bend> bend = FindBend(split, minimumTurn, BendSide::Concave))
  {
    const std::size_t vertex = split.cycles[bend->cycle][bend->middle];
    // The bend's middle is a vertex from now on, cut or not, so it is not found again.
    split.vertexHint[vertex] = true;
    Cut(split, vertex, bend->before, snapDistance);
    Cut(split, vertex, -1.0 * bend->after, snapDistance);
  }
  return split;
}

void SplitAtKinks(PatchSplit& split, double mildest, double sharpest, double minimumRun, double snapDistance)
{
  // Whether the boundary runs straight from position i of the cycle for minimumRun, in
  // direction `step` (+1 or -1), up to its next vertex; the run's direction.
  auto straightRun = [&](const std::vector<std::size_t>& cycle, std::size_t i,
                       int step) -> std::optional<Point2> {
    const std::size_t n = cycle.size();
    const Point2 from = split.points[cycle[i]];
    std::size_t k = i;
    Point2 direction{ 0.0, 0.0 };
    for (std::size_t walked = 0; walked < n; ++walked)
    {
      k = (k + n + static_cast<std::size_t>(step)) % n;
      const Point2 here = split.points[cycle[k]] - from;
      if (Length(direction) == 0.0)
      {
        direction = here;
      }
      else if (std::fabs(Degrees(std::atan2(Cross(direction, here), Dot(direction, here)))) >
        StraightTolerance)
      {
        return std::nullopt;
      }
      if (Length(here) >= minimumRun)
      {
        return direction;
      }
      if (split.vertexHint[cycle[k]])
      {
        return std::nullopt;
      }
    }
    return std::nullopt;
  };
  // A direction is square to the face where it runs along or across pieces of the cycle,
  // minimumRun long together, off the lines of the kink's own runs.
  const double tolerance = std::sin(StraightTolerance * Pi / 180.0);
  auto squareToFace = [&](const std::vector<std::size_t>& cycle, std::size_t at, Point2 d,
                        const std::array<Point2, 2>& runs) {
    const std::size_t n = cycle.size();
    const Point2 kink = split.points[cycle[at]];
    double square = 0.0;
    for (std::size_t k = 0; k < n; ++k)
    {
      const Point2 start = split.points[cycle[k]];
      const Point2 segment = split.points[cycle[(k + 1) % n]] - start;
      if (Length(segment) == 0.0)
      {
        continue;
      }
      const bool onARun = std::any_of(runs.begin(), runs.end(), [&](Point2 run) {
        return SineBetween(run, segment) <= tolerance &&
          std::fabs(Cross(run, start - kink)) <= tolerance * minimumRun * Length(run);
      });
      if (!onARun && (SineBetween(d, segment) <= tolerance || CosineBetween(d, segment) <= tolerance))
      {
        square += Length(segment);
      }
    }
    return square >= minimumRun;
  };
  struct Kink
  {
    std::size_t vertex;
    Point2 direction;
  };
  std::vector<Kink> kinks;
  for (const std::vector<std::size_t>& cycle : split.cycles)
  {
    for (std::size_t i = 0; i < cycle.size(); ++i)
    {
      const double turn = 180.0 - InteriorAngle(split.points, cycle, i);
      if (!split.vertexHint[cycle[i]] || turn < mildest || turn > sharpest)
      {
        continue;
      }
      const std::optional<Point2> back = straightRun(cycle, i, -1);
      const std::optional<Point2> ahead = straightRun(cycle, i, 1);
      if (!back || !ahead)
      {
        continue;
      }
      // Square to the run coming in or to the run going on, into the face (on the left of
      // the counter-clockwise cycle): whichever is square to the rest of the face.
      const Point2 in = -1.0 * *back;
      const Point2 acrossIn{ -in.y, in.x };
      const Point2 acrossOn{ -ahead->y, ahead->x };
      const bool alongIn = squareToFace(cycle, i, acrossIn, { in, *ahead });
      const bool alongOn = squareToFace(cycle, i, acrossOn, { in, *ahead });
      if (alongIn != alongOn)
      {
        kinks.push_back({ cycle[i], alongIn ? acrossIn : acrossOn });
      }
    }
  }
  for (const Kink& kink : kinks)
  {
    // A cut that ended on another face would give it a vertex, and its counts to the chain
    // of maps beside.
    Cut(split, kink.vertex, kink.direction, snapDistance, EndsBetweenFaces::Refused);
  }
}

void SplitRightTriangles(PatchSplit& split, double cornerAngle, double rightTolerance, double minimumLeg,
  double snapDistance)
{
  // A cut leaves its first part in place of the cycle and adds the others at the end, all
  // triangles like their parent: each is looked at in turn.
  for (std::size_t c = 0; c < split.cycles.size();)
  {
    if (!SplitRightTriangle(split, c, cornerAngle, rightTolerance, minimumLeg, snapDistance))
    {
      ++c;
    }
  }
}

void SplitThinReflexVertices(PatchSplit& split, double largestAngle, double maximumWidth)
{
  struct Across
  {
    std::size_t vertex;
    Point2 direction;
    double width;
  };
  std::vector<Across> cuts;
  for (const std::vector<std::size_t>& cycle : split.cycles)
  {
    const std::size_t n = cycle.size();
    for (std::size_t i = 0; i < n; ++i)
    {
      const double angle = InteriorAngle(split.points, cycle, i);
      if (!split.vertexHint[cycle[i]] || angle <= 180.0 + StraightTolerance || angle > largestAngle)
      {
        continue;
      }
      const Point2 bisector = Bisector(split.points, cycle, i);
      const auto hit = FirstHit(split, cycle, i, bisector);
      if (!hit)
      {
        continue;
      }
      const Point2 a = split.points[cycle[hit->first]];
      const Point2 where = a + hit->second * (split.points[cycle[(hit->first + 1) % n]] - a);
      const double width = Length(where - split.points[cycle[i]]);
      // Far thinner, the cut would be an edge of cells far below the element size (a
      // vertex 10^-4 from the boundary across, beside a virtual reflex vertex on
      // arcs:1:1:57609 of the property test: the quads there folded).
      if (width < maximumWidth && width >= ThinnestCutAcross * maximumWidth)
      {
        cuts.push_back({ cycle[i], bisector, width });
      }
    }
  }
  for (const Across& across : cuts)
  {
    // Snapped within a third of the width, the cut tilts by less than 18 degrees.
    Cut(split, across.vertex, across.direction, 0.3 * across.width);
  }
}

void SplitReflexVertices(PatchSplit& split, double largestAngle, double resolvedAngle, double snapDistance)
{
  // Each cycle's sharpest reflex vertex first, until none is left past largestAngle (each
  // cut leaves its vertex within it and its far end convex); the part cut off comes last,
  // to be looked at in its turn. A cycle that visits a point twice (a bridge walked both
  // ways) is no simple polygon: it is left for the mesher to refuse.
  for (std::size_t c = 0; c < split.cycles.size(); ++c)
  {
    if (VisitsAPointTwice(split.cycles[c]))
    {
      continue;
    }
    std::vector<std::size_t> left; // its vertices that no cut resolves
    for (;;)
    {
      const std::vector<std::size_t>& cycle = split.cycles[c];
      std::size_t sharpest = cycle.size();
      double sharpestAngle = largestAngle;
      for (std::size_t i = 0; i < cycle.size(); ++i)
      {
        const double angle = InteriorAngle(split.points, cycle, i);
        if (split.vertexHint[cycle[i]] && angle > sharpestAngle &&
          std::find(left.begin(), left.end(), cycle[i]) == left.end())
        {
          sharpest = i;
          sharpestAngle = angle;
        }
      }
      if (sharpest == cycle.size())
      {
        break;
      }
      const std::size_t vertex = cycle[sharpest];
      if (!CutReflexVertex(split, c, sharpest, largestAngle, resolvedAngle, snapDistance))
      {
        left.push_back(vertex);
      }
    }
  }
}

std::size_t CutReflexCandidate(PatchSplit& split, const std::vector<Point2>& tangled, double reach,
  double smallestAngle, double largestAngle, double resolvedAngle, double snapDistance, std::size_t candidate,
  std::optional<double>& factor)
{
  struct Candidate
  {
    std::size_t cycle;
    std::size_t position;
    double distance;
  };
  std::vector<Candidate> candidates;
  for (std::size_t c = 0; c < split.cycles.size(); ++c)
  {
    if (VisitsAPointTwice(split.cycles[c]))
    {
      continue;
    }
    for (std::size_t i = 0; i < split.cycles[c].size(); ++i)
    {
      const double angle = InteriorAngle(split.points, split.cycles[c], i);
      if (angle <= smallestAngle || angle > largestAngle)
      {
        continue;
      }
      double distance = reach;
      for (const Point2 node : tangled)
      {
        distance = std::min(distance, Length(node - split.points[split.cycles[c][i]]));
      }
      if (distance < reach)
      {
        candidates.push_back({ c, i, distance });
      }
    }
  }
  std::stable_sort(candidates.begin(), candidates.end(),
    [](const Candidate& a, const Candidate& b) { return a.distance < b.distance; });
  factor.reset();
  if (candidate < candidates.size())
  {
    const Candidate& cut = candidates[candidate];
    const std::size_t vertex = split.cycles[cut.cycle][cut.position];
    factor = CutReflexVertex(split, cut.cycle, cut.position, largestAngle, resolvedAngle, snapDistance);
    // A bend's point that was none (turning by less than the FeatureAngle) is one now.
    split.vertexHint[vertex] = split.vertexHint[vertex] || factor.has_value();
  }
  return candidates.size();
}

void MarkConvexBends(PatchSplit& split, double minimumTurn)
{
  while (const std::optional<Bend> bend = FindBend(split, minimumTurn, BendSide::Convex))
  {
    split.vertexHint[split.cycles[bend->cycle][bend->middle]] = true;
  }
}

} // namespace ags
