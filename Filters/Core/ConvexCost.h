// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file ConvexCost.h
 * @brief Convex piecewise-linear costs of an integer flow, and the operations that reduce
 * a network of them exactly (IntervalFlow.h): substitution, sum, infimal convolution.
 *
 * A count's cost w |x − t| on its bounds is one; joining two arcs in series adds their
 * costs, joining parallel arcs takes their infimal convolution (the least cost of sharing
 * a total flow), and both stay convex and piecewise linear, with integer slopes.
 */
#ifndef ags_ConvexCost_h
#define ags_ConvexCost_h

#include <cstddef>
#include <utility>
#include <vector>

namespace ags
{

/// A convex piecewise-linear cost of one flow on the integers of [lower, upper] (bounds
/// may be infinite): `slopes[i]` per unit between consecutive points of lower, `breaks`,
/// upper, non-decreasing. Flows may be negative: a reduced arc stands for a difference of
/// counts.
struct ConvexCost
{
  static constexpr long long Infinite = 1LL << 52;

  long long lower = -Infinite;
  long long upper = Infinite;
  std::vector<long long> breaks;
  std::vector<long long> slopes{ 0 };

  bool Empty() const { return this->lower > this->upper; }
  std::size_t Pieces() const { return this->slopes.size(); }
  long long PieceStart(std::size_t i) const { return i == 0 ? this->lower : this->breaks[i - 1]; }
  long long PieceEnd(std::size_t i) const { return i == this->breaks.size() ? this->upper : this->breaks[i]; }

  /// The smallest minimiser; none (Infinite) when the cost falls without end.
  long long ArgMin() const;
};

/// x -> cost(sign * x + offset), sign = ±1.
ConvexCost Substituted(const ConvexCost& cost, long long sign, long long offset);

/// The sum of two costs, on the intersection of their ranges (Empty when they miss).
ConvexCost Sum(const ConvexCost& a, const ConvexCost& b);

/// The infimal convolution: at each total flow, the least cost of a + b sharing it.
ConvexCost InfimalConvolution(const ConvexCost& a, const ConvexCost& b);

/// Flows of a and b summing to `total` (in the convolution's range) at the least cost, as
/// the infimal convolution shares it out.
std::pair<long long, long long> SplitOptimally(const ConvexCost& a, const ConvexCost& b, long long total);

} // namespace ags

#endif
