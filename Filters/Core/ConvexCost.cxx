// SPDX-License-Identifier: GPL-3.0-or-later
#include "ConvexCost.h"

#include <algorithm>
#include <cstdlib>

namespace ags
{

long long ConvexCost::ArgMin() const
{
  for (std::size_t i = 0; i < this->slopes.size(); ++i)
  {
    if (this->slopes[i] >= 0)
    {
      return this->PieceStart(i);
    }
  }
  return this->upper;
}

namespace
{

long long Shifted(long long x, long long offset)
{
  return std::llabs(x) >= ConvexCost::Infinite ? x : x + offset;
}

/// The unit steps away from a cost's minimiser, cheapest first on each side: (length,
/// price per unit), a length Infinite for an unbounded side.
struct Steps
{
  std::vector<std::pair<long long, long long>> up;
  std::vector<std::pair<long long, long long>> down;
};

Steps StepsFromMinimum(const ConvexCost& cost)
{
  Steps steps;
  const long long minimum = cost.ArgMin();
  for (std::size_t i = 0; i < cost.Pieces(); ++i)
  {
    const long long start = cost.PieceStart(i);
    const long long end = cost.PieceEnd(i);
    const long long length = std::max(start, end) >= ConvexCost::Infinite || std::min(start, end) <= -ConvexCost::Infinite
      ? ConvexCost::Infinite
      : end - start;
    if (length == 0)
    {
      continue; // the one point of a fixed count's range: no step to take
    }
    if (start >= minimum)
    {
      steps.up.emplace_back(length, cost.slopes[i]);
    }
    else
    {
      steps.down.emplace_back(length, -cost.slopes[i]);
    }
  }
  std::reverse(steps.down.begin(), steps.down.end());
  return steps;
}

/// Visits the steps of two costs cheapest first (ties to the first), as an infimal
/// convolution takes them, up to the first unbounded one (dearer steps are never taken):
/// visit(fromFirst, length, price) returns false to stop.
template <typename Visit>
void MergeSteps(const std::vector<std::pair<long long, long long>>& first,
  const std::vector<std::pair<long long, long long>>& second, Visit visit)
{
  std::size_t i = 0;
  std::size_t j = 0;
  while (i < first.size() || j < second.size())
  {
    const bool fromFirst = j == second.size() || (i < first.size() && first[i].second <= second[j].second);
    const auto& [length, price] = fromFirst ? first[i] : second[j];
    if (!visit(fromFirst, length, price) || length >= ConvexCost::Infinite)
    {
      return;
    }
    (fromFirst ? i : j) += 1;
  }
}

} // namespace

ConvexCost Substituted(const ConvexCost& cost, long long sign, long long offset)
{
  if (sign > 0)
  {
    ConvexCost shifted = cost;
    shifted.lower = Shifted(cost.lower, -offset);
    shifted.upper = Shifted(cost.upper, -offset);
    for (long long& b : shifted.breaks)
    {
      b -= offset;
    }
    return shifted;
  }
  // cost(offset - x): the points mirrored, the slopes negated and reversed.
  ConvexCost mirrored;
  mirrored.lower = Shifted(-cost.upper, offset);
  mirrored.upper = Shifted(-cost.lower, offset);
  mirrored.breaks.assign(cost.breaks.rbegin(), cost.breaks.rend());
  for (long long& b : mirrored.breaks)
  {
    b = offset - b;
  }
  mirrored.slopes.assign(cost.slopes.rbegin(), cost.slopes.rend());
  for (long long& slope : mirrored.slopes)
  {
    slope = -slope;
  }
  return mirrored;
}

ConvexCost Sum(const ConvexCost& a, const ConvexCost& b)
{
  ConvexCost sum;
  sum.lower = std::max(a.lower, b.lower);
  sum.upper = std::min(a.upper, b.upper);
  sum.slopes.clear();
  if (sum.Empty())
  {
    return sum;
  }
  std::size_t i = 0;
  std::size_t j = 0;
  long long at = sum.lower;
  while (i + 1 < a.Pieces() && a.PieceEnd(i) <= at)
  {
    ++i;
  }
  while (j + 1 < b.Pieces() && b.PieceEnd(j) <= at)
  {
    ++j;
  }
  for (;;)
  {
    const long long slope = a.slopes[i] + b.slopes[j];
    if (!sum.slopes.empty() && sum.slopes.back() == slope)
    {
      sum.breaks.pop_back(); // one piece with the one before
    }
    else
    {
      sum.slopes.push_back(slope);
    }
    const long long next = std::min(a.PieceEnd(i), b.PieceEnd(j));
    if (next >= sum.upper)
    {
      return sum;
    }
    sum.breaks.push_back(next);
    at = next;
    i += a.PieceEnd(i) == at;
    j += b.PieceEnd(j) == at;
  }
}

ConvexCost InfimalConvolution(const ConvexCost& a, const ConvexCost& b)
{
  const Steps sa = StepsFromMinimum(a);
  const Steps sb = StepsFromMinimum(b);
  const long long minimum = a.ArgMin() + b.ArgMin();
  std::vector<std::pair<long long, long long>> pieces; // (start, slope), left to right
  long long at = minimum;
  MergeSteps(sa.down, sb.down, [&](bool, long long length, long long price) {
    at = length >= ConvexCost::Infinite ? -ConvexCost::Infinite : at - length;
    pieces.emplace_back(at, -price);
    return true;
  });
  std::reverse(pieces.begin(), pieces.end());
  ConvexCost result;
  result.lower = at;
  at = minimum;
  MergeSteps(sa.up, sb.up, [&](bool, long long length, long long price) {
    pieces.emplace_back(at, price);
    at = length >= ConvexCost::Infinite ? ConvexCost::Infinite : at + length;
    return true;
  });
  result.upper = at;
  if (!pieces.empty())
  {
    result.slopes.assign(1, pieces[0].second);
  }
  for (std::size_t k = 1; k < pieces.size(); ++k)
  {
    if (pieces[k].second != result.slopes.back()) // equal neighbouring slopes: one piece
    {
      result.breaks.push_back(pieces[k].first);
      result.slopes.push_back(pieces[k].second);
    }
  }
  return result;
}

std::pair<long long, long long> SplitOptimally(const ConvexCost& a, const ConvexCost& b, long long total)
{
  long long flows[2] = { a.ArgMin(), b.ArgMin() };
  const Steps sa = StepsFromMinimum(a);
  const Steps sb = StepsFromMinimum(b);
  const bool rising = total >= flows[0] + flows[1];
  long long units = std::llabs(total - flows[0] - flows[1]);
  MergeSteps(rising ? sa.up : sa.down, rising ? sb.up : sb.down, [&](bool first, long long length, long long) {
    const long long taken = std::min(length, units);
    flows[first ? 0 : 1] += rising ? taken : -taken;
    units -= taken;
    return units > 0;
  });
  return { flows[0], flows[1] };
}

} // namespace ags
