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

} // namespace

double QuadScaledJacobian(const Point2& a, const Point2& b, const Point2& c, const Point2& d)
{
  return std::min({ CornerJacobian(a, b, d), CornerJacobian(b, c, a), CornerJacobian(c, d, b),
    CornerJacobian(d, a, c) });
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

bool AnyScaledJacobianBelow(const std::vector<Point2>& nodes, const std::vector<Quad>& quads,
  std::size_t firstQuad, double threshold)
{
  const double squared = threshold * threshold;
  for (std::size_t q = firstQuad; q < quads.size(); ++q)
  {
    const Quad& quad = quads[q];
    const Point2 p[4] = { nodes[quad[0]], nodes[quad[1]], nodes[quad[2]], nodes[quad[3]] };
    const Point2 edge[4] = { p[1] - p[0], p[2] - p[1], p[3] - p[2], p[0] - p[3] };
    const double length[4] = { Dot(edge[0], edge[0]), Dot(edge[1], edge[1]), Dot(edge[2], edge[2]),
      Dot(edge[3], edge[3]) };
    for (std::size_t k = 0; k < 4; ++k)
    {
      const std::size_t before = (k + 3) % 4;
      const double cross = -Cross(edge[k], edge[before]);
      const double lengths = length[k] * length[before];
      const bool below = threshold > 0.0 ? (cross <= 0.0 || cross * cross < squared * lengths)
                                         : cross <= threshold * std::sqrt(lengths);
      if (below)
      {
        return true;
      }
    }
  }
  return false;
}

/// Rows of a patch between progress reports (and abort checks): patches smaller than this,
/// nearly all of them, never report; a row of a 10^7-quad patch takes some 30 µs.
constexpr std::size_t RowsPerReport = 64;

std::size_t FillPatch(const std::array<std::vector<std::size_t>, 4>& sides,
  std::vector<Point2>& nodes, std::vector<Quad>& quads, const ProgressCallback& progress)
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

  const std::size_t first = nodes.size();
  Reserve(nodes, first + (n - 1) * (m - 1));
  const LoopProgress rowProgress(progress, m, 0.0, 1.0, RowsPerReport);
  for (std::size_t j = 1; j < m; ++j)
  {
    rowProgress(j);
    const Point2 l = nodes[left[j]];
    const Point2 r = nodes[right[j]];
    const double etaL = etaLeft[j];
    const double etaSlope = etaRight[j] - etaLeft[j];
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
      nodes.push_back(p);
    }
  }
  // The node ids of grid rows j and j + 1: boundary nodes from the sides, the rest from
  // above; each row's cells between them.
  Reserve(quads, quads.size() + n * m);
  std::vector<std::size_t> below(bottom.begin(), bottom.end());
  std::vector<std::size_t> above(n + 1);
  for (std::size_t j = 0; j < m; ++j)
  {
    if (j + 1 == m)
    {
      above.assign(top.begin(), top.end());
    }
    else
    {
      above[0] = left[j + 1];
      std::iota(above.begin() + 1, above.end() - 1, first + j * (n - 1));
      above[n] = right[j + 1];
    }
    for (std::size_t i = 0; i < n; ++i)
    {
      quads.push_back({ below[i], below[i + 1], above[i + 1], above[i] });
    }
    std::swap(below, above);
  }
  return first;
}

std::vector<bool> SmoothInterior(std::vector<Point2>& nodes, std::size_t firstMovable,
  const std::vector<Quad>& quads, int iterations)
{
  const std::size_t movableCount = nodes.size() - firstMovable;
  std::vector<bool> moved(movableCount, false);
  // Cells and neighbours of each movable node.
  std::vector<std::vector<std::size_t>> cellsOf(movableCount);
  std::vector<std::vector<std::size_t>> neighboursOf(movableCount);
  for (std::size_t c = 0; c < quads.size(); ++c)
  {
    for (std::size_t k = 0; k < 4; ++k)
    {
      const std::size_t node = quads[c][k];
      if (node < firstMovable)
      {
        continue;
      }
      const std::size_t local = node - firstMovable;
      cellsOf[local].push_back(c);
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
  for (int iteration = 0; iteration < iterations; ++iteration)
  {
    bool anyMoved = false;
    for (std::size_t local = 0; local < movableCount; ++local)
    {
      if (neighboursOf[local].empty())
      {
        continue;
      }
      Point2 centroid;
      for (std::size_t neighbour : neighboursOf[local])
      {
        centroid = centroid + nodes[neighbour];
      }
      centroid = (1.0 / static_cast<double>(neighboursOf[local].size())) * centroid;
      Point2& node = nodes[firstMovable + local];
      const Point2 before = node;
      const double step = Length(centroid - before);
      const double worstBefore = worstCell(local);
      node = centroid;
      if (worstCell(local) < worstBefore)
      {
        node = before;
        continue;
      }
      // Moves below a millionth of the local cell size do not count as work left.
      if (step > 1e-6 * Length(nodes[neighboursOf[local][0]] - before))
      {
        anyMoved = true;
        moved[local] = true;
      }
    }
    if (!anyMoved)
    {
      break;
    }
  }
  return moved;
}

} // namespace ags
