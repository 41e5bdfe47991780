// SPDX-License-Identifier: GPL-3.0-or-later
#include "Transfinite.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <limits>

namespace ags
{
namespace
{

/// Arclength fractions of a side's nodes, 0 at its start, 1 at its end.
std::vector<double> Fractions(const std::vector<std::size_t>& side, const std::vector<Point2>& nodes)
{
  std::vector<double> fraction(side.size(), 0.0);
  for (std::size_t k = 1; k < side.size(); ++k)
  {
    fraction[k] = fraction[k - 1] + Length(nodes[side[k]] - nodes[side[k - 1]]);
  }
  const double total = fraction.back();
  for (double& f : fraction)
  {
    f = total > 0.0 ? f / total : 0.0;
  }
  return fraction;
}

/// Room for `size` items, growing geometrically: patches are filled one after another
/// into the same vectors, and reserving each one's exact size would copy them every time.
template <typename Item>
void Reserve(std::vector<Item>& items, std::size_t size)
{
  if (size > items.capacity())
  {
    items.reserve(std::max(size, 2 * items.capacity()));
  }
}

double CornerJacobian(const Point2& corner, const Point2& next, const Point2& previous)
{
  const Point2 e1 = next - corner;
  const Point2 e2 = previous - corner;
  const double lengths = Length(e1) * Length(e2);
  return lengths > 0.0 ? Cross(e1, e2) / lengths : -1.0;
}

/// Whether a corner with the cross product `cross` of its two edges (counter-clockwise) and
/// the product `lengths` of their squared lengths has a scaled Jacobian below `threshold`
/// (`squared` its square): without a square root where the threshold is positive.
bool CornerBelow(double cross, double lengths, double threshold, double squared)
{
  return threshold > 0.0 ? (cross <= 0.0 || cross * cross < squared * lengths) : cross <= threshold * std::sqrt(lengths);
}

/// Appends the quads of one grid row, between the node ids `below` and `above` (each from
/// the left side to the right); whether one of them has a scaled Jacobian below `threshold`
/// (unless `check` is false). Each vertical edge is measured once, for the quads on both of
/// its sides.
bool AddRow(const std::vector<std::size_t>& below, const std::vector<std::size_t>& above,
  const std::vector<Point2>& nodes, std::vector<Quad>& quads, bool check, double threshold)
{
  const std::size_t n = below.size() - 1;
  for (std::size_t i = 0; i < n; ++i)
  {
    quads.push_back({ static_cast<std::uint32_t>(below[i]), static_cast<std::uint32_t>(below[i + 1]),
      static_cast<std::uint32_t>(above[i + 1]), static_cast<std::uint32_t>(above[i]) });
  }
  if (!check)
  {
    return false;
  }
  const double squared = threshold * threshold;
  Point2 left = nodes[above[0]] - nodes[below[0]];
  double leftLength = Dot(left, left);
  for (std::size_t i = 0; i < n; ++i)
  {
    const Point2 b0 = nodes[below[i]];
    const Point2 a1 = nodes[above[i + 1]];
    const Point2 bottom = nodes[below[i + 1]] - b0;
    const Point2 right = a1 - nodes[below[i + 1]];
    const Point2 top = a1 - nodes[above[i]];
    const double bottomLength = Dot(bottom, bottom);
    const double rightLength = Dot(right, right);
    const double topLength = Dot(top, top);
    if (CornerBelow(Cross(bottom, left), bottomLength * leftLength, threshold, squared) ||
      CornerBelow(Cross(bottom, right), rightLength * bottomLength, threshold, squared) ||
      CornerBelow(Cross(top, right), topLength * rightLength, threshold, squared) ||
      CornerBelow(Cross(top, left), leftLength * topLength, threshold, squared))
    {
      return true;
    }
    left = right;
    leftLength = rightLength;
  }
  return false;
}

/// Where a node can move to raise the smallest signed corner area of its cells most (the
/// untangling step of Freitag and Plassmann's local optimization): each corner area the node
/// takes part in (as the corner or an end of its two edges) is affine in the node's
/// position, so the best position within a box of half-width `reach` around it solves a
/// linear program in (dx, dy, t) — maximize t with every area >= t — whose optimum lies
/// where three of its constraints meet; with so few (at most 12 areas and 4 box sides) all
/// triples are tried. Returns the node's own position when nothing raises the smallest.
Point2 UntangledPosition(const std::vector<Point2>& nodes, std::size_t node,
  const std::vector<Quad>& quads, const std::vector<std::size_t>& cells, double reach)
{
  struct Constraint
  {
    double a = 0.0, b = 0.0, c = 0.0, d = 0.0; ///< a dx + b dy + c t + d >= 0
  };
  std::vector<Constraint> constraints;
  const Point2 p0 = nodes[node];
  double current = std::numeric_limits<double>::max();
  for (std::size_t cell : cells)
  {
    const Quad& q = quads[cell];
    for (std::size_t k = 0; k < 4; ++k)
    {
      const std::size_t corner = q[k];
      const std::size_t next = q[(k + 1) % 4];
      const std::size_t previous = q[(k + 3) % 4];
      if (corner != node && next != node && previous != node)
      {
        continue; // the opposite corner does not move with the node
      }
      // The corner's area as a function of the node's offset (dx, dy), in coordinates
      // relative to the node: affine, so its value and two differences give it exactly.
      auto area = [&](Point2 offset) {
        auto at = [&](std::size_t n) { return n == node ? offset : nodes[n] - p0; };
        return Cross(at(next) - at(corner), at(previous) - at(corner));
      };
      const double here = area({ 0.0, 0.0 });
      constraints.push_back({ area({ 1.0, 0.0 }) - here, area({ 0.0, 1.0 }) - here, -1.0, here });
      current = std::min(current, here);
    }
  }
  for (const auto& [a, b] : { std::pair{ 1.0, 0.0 }, { -1.0, 0.0 }, { 0.0, 1.0 }, { 0.0, -1.0 } })
  {
    constraints.push_back({ a, b, 0.0, reach });
  }
  double best = current;
  Point2 bestOffset;
  const std::size_t m = constraints.size();
  const double tolerance = 1e-12 * reach * reach;
  for (std::size_t i = 0; i < m; ++i)
  {
    for (std::size_t j = i + 1; j < m; ++j)
    {
      for (std::size_t k = j + 1; k < m; ++k)
      {
        const Constraint& u = constraints[i];
        const Constraint& v = constraints[j];
        const Constraint& w = constraints[k];
        // Cramer's rule on the three constraints held as equalities.
        const double det = u.a * (v.b * w.c - v.c * w.b) - u.b * (v.a * w.c - v.c * w.a) + u.c * (v.a * w.b - v.b * w.a);
        if (std::fabs(det) < 1e-300)
        {
          continue;
        }
        const double dx = (-u.d * (v.b * w.c - v.c * w.b) + u.b * (v.d * w.c - v.c * w.d) - u.c * (v.d * w.b - v.b * w.d)) / det;
        const double dy = (u.a * (-v.d * w.c + v.c * w.d) + u.d * (v.a * w.c - v.c * w.a) + u.c * (-v.a * w.d + v.d * w.a)) / det;
        const double t = (u.a * (-v.b * w.d + v.d * w.b) - u.b * (-v.a * w.d + v.d * w.a) - u.d * (v.a * w.b - v.b * w.a)) / det;
        if (!(t > best) || !std::isfinite(dx) || !std::isfinite(dy))
        {
          continue;
        }
        const bool feasible = std::all_of(constraints.begin(), constraints.end(), [&](const Constraint& g) {
          return g.a * dx + g.b * dy + g.c * t + g.d >= -tolerance;
        });
        if (feasible)
        {
          best = t;
          bestOffset = { dx, dy };
        }
      }
    }
  }
  return p0 + bestOffset;
}

} // namespace

double QuadScaledJacobian(const Point2& a, const Point2& b, const Point2& c, const Point2& d)
{
  return std::min({ CornerJacobian(a, b, d), CornerJacobian(b, c, a), CornerJacobian(c, d, b),
    CornerJacobian(d, a, c) });
}

bool IsFlatOrInverted(const std::vector<Point2>& nodes, const Quad& quad)
{
  return QuadScaledJacobian(nodes[quad[0]], nodes[quad[1]], nodes[quad[2]], nodes[quad[3]]) <= 0.0;
}

std::size_t FlatOrInvertedQuads(
  const std::vector<Point2>& nodes, const std::vector<Quad>& quads, std::size_t first, std::size_t end)
{
  return static_cast<std::size_t>(std::count_if(quads.begin() + static_cast<std::ptrdiff_t>(first),
    quads.begin() + static_cast<std::ptrdiff_t>(end), [&](const Quad& q) { return IsFlatOrInverted(nodes, q); }));
}

double MinimumScaledJacobian(const std::vector<Point2>& nodes, const std::vector<Quad>& quads)
{
  double minimum = 1.0;
  for (const Quad& q : quads)
  {
    minimum = std::min(minimum, QuadScaledJacobian(nodes[q[0]], nodes[q[1]], nodes[q[2]], nodes[q[3]]));
  }
  return minimum;
}

/// Rows of a patch between progress reports (and abort checks): patches smaller than this,
/// nearly all of them, never report; a row of a 10^7-quad patch takes some 30 µs.
constexpr std::size_t RowsPerReport = 64;

FilledPatch FillPatch(const std::array<std::vector<std::size_t>, 4>& sides, std::vector<Point2>& nodes,
  std::vector<Quad>& quads, double threshold, const ProgressCallback& progress)
{
  const std::size_t n = sides[0].size() - 1; // cells along sides 0 and 2
  const std::size_t m = sides[1].size() - 1; // cells along sides 1 and 3
  // Bottom and top run from the left side to the right, left and right from bottom to top.
  const std::vector<std::size_t>& bottom = sides[0];
  const std::vector<std::size_t> top(sides[2].rbegin(), sides[2].rend());
  const std::vector<std::size_t>& right = sides[1];
  const std::vector<std::size_t> left(sides[3].rbegin(), sides[3].rend());
  const std::vector<double> xiBottom = Fractions(bottom, nodes);
  const std::vector<double> xiTop = Fractions(top, nodes);
  const std::vector<double> etaLeft = Fractions(left, nodes);
  const std::vector<double> etaRight = Fractions(right, nodes);
  const Point2 p00 = nodes[bottom.front()];
  const Point2 p10 = nodes[bottom.back()];
  const Point2 p01 = nodes[top.front()];
  const Point2 p11 = nodes[top.back()];

  FilledPatch filled{ nodes.size(), false };
  Reserve(nodes, filled.firstNode + (n - 1) * (m - 1));
  Reserve(quads, quads.size() + n * m);
  // Row by row: grid row j's nodes, then the cells between rows j - 1 and j, checked while
  // both rows are in cache. The node ids of a row: its ends from the sides, the rest new.
  std::vector<std::size_t> below(bottom.begin(), bottom.end());
  std::vector<std::size_t> above(n + 1);
  const LoopProgress rowProgress(progress, m, 0.0, 1.0, RowsPerReport);
  for (std::size_t j = 1; j <= m; ++j)
  {
    if (j == m)
    {
      above.assign(top.begin(), top.end());
    }
    else
    {
      rowProgress(j);
      const Point2 l = nodes[left[j]];
      const Point2 r = nodes[right[j]];
      const double etaL = etaLeft[j];
      const double etaSlope = etaRight[j] - etaLeft[j];
      above[0] = left[j];
      for (std::size_t i = 1; i < n; ++i)
      {
        const double xiSlope = xiTop[i] - xiBottom[i];
        // Where the grid line from bottom i to top i meets the one from left j to right j.
        const double xi = (xiBottom[i] + etaL * xiSlope) / (1.0 - xiSlope * etaSlope);
        const double eta = etaL + xi * etaSlope;
        const Point2 b = nodes[bottom[i]];
        const Point2 t = nodes[top[i]];
        const Point2 p = (1.0 - eta) * b + eta * t + (1.0 - xi) * l + xi * r -
          ((1.0 - xi) * (1.0 - eta) * p00 + xi * (1.0 - eta) * p10 + (1.0 - xi) * eta * p01 +
            xi * eta * p11);
        above[i] = nodes.size();
        nodes.push_back(p);
      }
      above[n] = right[j];
    }
    filled.anyBelow = AddRow(below, above, nodes, quads, !filled.anyBelow, threshold) || filled.anyBelow;
    std::swap(below, above);
  }
  return filled;
}

/// Sweeps of the untangling step at most, after the centroids, and of the centroids after
/// it: a tangle of a few cells across takes dozens (8 left a star's sliver folded), and
/// only the nodes whose cells changed are visited again.
constexpr int UntanglingSweeps = 50;
/// What one untangling step costs in SmoothInterior's work units (a node's step to its
/// centroid, with the scaled Jacobians of its cells before and after, is one): its linear
/// program tries a few hundred triples of constraints (measured: some 80 centroid steps).
constexpr std::size_t UntanglingStepWork = 80;

std::vector<bool> SmoothInterior(std::vector<Point2>& nodes, const std::vector<std::size_t>& movable,
  const std::vector<Quad>& quads, int iterations, std::size_t workBudget)
{
  const std::size_t movableCount = movable.size();
  std::vector<bool> moved(movableCount, false);
  // Cells and neighbours of each movable node, and the movable nodes of its cells.
  std::vector<std::vector<std::size_t>> cellsOf(movableCount);
  std::vector<std::vector<std::size_t>> neighboursOf(movableCount);
  std::vector<std::vector<std::size_t>> movableOfCell(quads.size());
  for (std::size_t c = 0; c < quads.size(); ++c)
  {
    for (std::size_t k = 0; k < 4; ++k)
    {
      const std::size_t node = quads[c][k];
      const auto at = std::lower_bound(movable.begin(), movable.end(), node);
      if (at == movable.end() || *at != node)
      {
        continue;
      }
      const std::size_t local = static_cast<std::size_t>(at - movable.begin());
      cellsOf[local].push_back(c);
      movableOfCell[c].push_back(local);
      for (std::size_t neighbour : { quads[c][(k + 1) % 4], quads[c][(k + 3) % 4] })
      {
        auto& list = neighboursOf[local];
        if (std::find(list.begin(), list.end(), neighbour) == list.end())
        {
          list.push_back(neighbour);
        }
      }
    }
  }
  auto worstCell = [&](std::size_t local) {
    double worst = std::numeric_limits<double>::max();
    for (std::size_t c : cellsOf[local])
    {
      const Quad& q = quads[c];
      worst = std::min(worst, QuadScaledJacobian(nodes[q[0]], nodes[q[1]], nodes[q[2]], nodes[q[3]]));
    }
    return worst;
  };
  // A node's step depends only on the nodes of its cells: one whose cells are as they were
  // when it last stepped would step to where it is, and is skipped. Only nodes near where
  // something still moves are visited, so a tangle the steps cannot mend costs a sweep of
  // its own nodes, not of the whole patch.
  std::vector<char> stale(movableCount, 1);
  // The work done, against `limit`: the centroids first may use half the budget, so that
  // the untangling that follows has room.
  std::size_t work = 0;
  std::size_t limit = workBudget / 2;
  // One sweep over the nodes: each moves to where `target` puts it, if `judged` only where
  // that raises (or keeps) the smallest scaled Jacobian of its cells; whether any moved by
  // more than a millionth of its local cell size (and the work left is not spent).
  auto sweep = [&](const auto& target, bool judged) {
    bool anyMoved = false;
    for (std::size_t local = 0; local < movableCount; ++local)
    {
      if (!stale[local] || neighboursOf[local].empty())
      {
        continue;
      }
      if (work >= limit)
      {
        return false;
      }
      ++work;
      stale[local] = 0;
      Point2& node = nodes[movable[local]];
      const Point2 before = node;
      const double worstBefore = worstCell(local);
      if (!target(local, worstBefore, node))
      {
        continue;
      }
      if (judged && worstCell(local) < worstBefore)
      {
        node = before;
        continue;
      }
      if (node.x != before.x || node.y != before.y)
      {
        for (std::size_t c : cellsOf[local])
        {
          for (std::size_t other : movableOfCell[c])
          {
            stale[other] = 1;
          }
        }
      }
      if (Length(node - before) > 1e-6 * Length(nodes[neighboursOf[local][0]] - before))
      {
        anyMoved = true;
        moved[local] = true;
      }
    }
    return anyMoved;
  };
  // Each kind of step starts with every node to visit.
  auto sweeps = [&](int count, const auto& target, bool judged) {
    std::fill(stale.begin(), stale.end(), 1);
    int done = 0;
    for (; done < count && sweep(target, judged); ++done)
    {
    }
    return done;
  };
  auto toCentroid = [&](std::size_t local, double, Point2& node) {
    Point2 centroid;
    for (std::size_t neighbour : neighboursOf[local])
    {
      centroid = centroid + nodes[neighbour];
    }
    node = (1.0 / static_cast<double>(neighboursOf[local].size())) * centroid;
    return true;
  };
  // Only nodes with an inverted or flat cell; within the reach of their farthest neighbour.
  auto untangled = [&](std::size_t local, double worst, Point2& node) {
    if (worst > 0.0)
    {
      return false;
    }
    double reach = 0.0;
    for (std::size_t neighbour : neighboursOf[local])
    {
      reach = std::max(reach, Length(nodes[neighbour] - node));
    }
    work += UntanglingStepWork;
    node = UntangledPosition(nodes, movable[local], quads, cellsOf[local], reach);
    return true;
  };
  sweeps(iterations, toCentroid, true);
  limit = workBudget;
  // Cells the centroids left inverted: untangled, then smoothed again. An untangling step
  // raises the smallest corner area of the node's cells (or leaves the node where it is),
  // but neither judge of it mends every tangle: judged by the smallest scaled Jacobian
  // (corner areas over edge lengths, which can fall while cells untangle, an edge growing)
  // nodes stay where untangling would free their cells (6 of the property test's 12 faces
  // with a flat or inverted quad), and unjudged, the smallest area rises while good cells
  // turn over (a fan at a hole: 2 inverted quads became 36). The judged steps first; where
  // cells stay inverted, the unjudged ones from the same start, and the better is kept.
  const int untanglingSweeps = std::min(iterations, UntanglingSweeps);
  auto untangle = [&](bool judged) {
    if (sweeps(untanglingSweeps, untangled, judged) > 0)
    {
      sweeps(untanglingSweeps, toCentroid, true);
    }
    return FlatOrInvertedQuads(nodes, quads, 0, quads.size());
  };
  auto positions = [&]() {
    std::vector<Point2> at(movableCount);
    for (std::size_t local = 0; local < movableCount; ++local)
    {
      at[local] = nodes[movable[local]];
    }
    return at;
  };
  auto restore = [&](const std::vector<Point2>& at) {
    for (std::size_t local = 0; local < movableCount; ++local)
    {
      nodes[movable[local]] = at[local];
    }
  };
  const std::vector<Point2> start = positions();
  const std::vector<bool> movedBefore = moved;
  const auto judgedInverted = untangle(true);
  if (judgedInverted > 0)
  {
    const std::vector<Point2> judged = positions();
    const std::vector<bool> judgedMoved = moved;
    restore(start);
    moved = movedBefore;
    if (untangle(false) >= judgedInverted)
    {
      restore(judged);
      moved = judgedMoved;
    }
  }
  return moved;
}

} // namespace ags
