// SPDX-License-Identifier: GPL-3.0-or-later
// Convex piecewise-linear costs: on random costs (bounded, half-bounded and unbounded
// ranges, single points, up to fifteen pieces) substitution, sums and infimal
// convolutions agree with evaluating and minimising by brute force over a window, and the
// optimal split of a total costs what the convolution says.
#include "ConvexCost.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <optional>
#include <random>

namespace
{
using ags::ConvexCost;

bool InRange(const ConvexCost& cost, long long x)
{
  return x >= cost.lower && x <= cost.upper;
}

/// The slope on [x, x + 1], by looking the piece up.
long long SlopeAt(const ConvexCost& cost, long long x)
{
  for (std::size_t i = 0; i < cost.Pieces(); ++i)
  {
    if (cost.PieceStart(i) <= x && x < cost.PieceEnd(i))
    {
      return cost.slopes[i];
    }
  }
  ADD_FAILURE() << "no piece holds " << x;
  return 0;
}

/// The cost at x against its value at the range's point nearest 0 (the slopes summed),
/// or none outside the range.
std::optional<long long> CostAt(const ConvexCost& cost, long long x)
{
  if (!InRange(cost, x))
  {
    return std::nullopt;
  }
  const long long reference = std::clamp(0LL, cost.lower, cost.upper);
  long long value = 0;
  for (long long u = std::min(x, reference); u < std::max(x, reference); ++u)
  {
    value += (x > reference ? 1 : -1) * SlopeAt(cost, u);
  }
  return value;
}

/// A random convex cost: a range that may be unbounded on either side or a single point,
/// slopes rising from negative to positive past its ends.
ConvexCost RandomCost(std::mt19937& random)
{
  const bool boundedBelow = random() % 3 != 0;
  const bool boundedAbove = random() % 3 != 0;
  ConvexCost cost;
  cost.lower = boundedBelow ? static_cast<long long>(random() % 10) - 5 : -ConvexCost::Infinite;
  cost.upper = boundedAbove ? (boundedBelow ? cost.lower : -5) + static_cast<long long>(random() % 8)
                            : ConvexCost::Infinite;
  long long slope = -1 - static_cast<long long>(random() % 5);
  cost.slopes.assign(1, slope);
  long long at = boundedBelow ? cost.lower : -12;
  for (unsigned pieces = random() % 15; pieces > 0; --pieces)
  {
    at += 1 + static_cast<long long>(random() % 3);
    if (at >= cost.upper)
    {
      break;
    }
    slope += static_cast<long long>(random() % 3); // equal neighbours too, which stay apart
    cost.breaks.push_back(at);
    cost.slopes.push_back(slope);
  }
  if (!boundedAbove)
  {
    cost.breaks.push_back(at + 1);
    cost.slopes.push_back(std::max(slope + 1, 1LL)); // rising without end
  }
  return cost;
}

constexpr long long Window = 15;

TEST(ConvexCost, SubstitutionsAndSumsAgreeWithEvaluation)
{
  std::mt19937 random(11);
  for (int trial = 0; trial < 3000; ++trial)
  {
    const ConvexCost a = RandomCost(random);
    const ConvexCost b = RandomCost(random);
    for (const long long sign : { 1LL, -1LL })
    {
      for (const long long offset : { -2LL, 0LL, 3LL })
      {
        const ConvexCost substituted = ags::Substituted(a, sign, offset);
        for (long long x = -Window; x < Window; ++x)
        {
          ASSERT_EQ(InRange(substituted, x), InRange(a, sign * x + offset)) << trial;
          if (InRange(substituted, x) && InRange(substituted, x + 1))
          {
            EXPECT_EQ(*CostAt(substituted, x + 1) - *CostAt(substituted, x),
              *CostAt(a, sign * (x + 1) + offset) - *CostAt(a, sign * x + offset))
              << trial;
          }
        }
      }
    }
    const ConvexCost sum = ags::Sum(a, b);
    for (long long x = -Window; x < Window; ++x)
    {
      ASSERT_EQ(!sum.Empty() && InRange(sum, x), InRange(a, x) && InRange(b, x)) << trial;
      if (!sum.Empty() && InRange(sum, x) && InRange(sum, x + 1))
      {
        EXPECT_EQ(*CostAt(sum, x + 1) - *CostAt(sum, x),
          *CostAt(a, x + 1) - *CostAt(a, x) + *CostAt(b, x + 1) - *CostAt(b, x))
          << trial;
      }
    }
  }
}

TEST(ConvexCost, InfimalConvolutionIsTheLeastCostOfEverySplit)
{
  std::mt19937 random(12);
  for (int trial = 0; trial < 3000; ++trial)
  {
    const ConvexCost a = RandomCost(random);
    const ConvexCost b = RandomCost(random);
    const ConvexCost convolution = ags::InfimalConvolution(a, b);
    for (std::size_t i = 1; i < convolution.Pieces(); ++i)
    {
      ASSERT_LT(convolution.PieceStart(i - 1), convolution.PieceStart(i)) << trial;
      ASSERT_LT(convolution.slopes[i - 1], convolution.slopes[i]) << trial;
    }
    std::optional<long long> previous; // the least cost at total - 1, and the convolution's
    std::optional<long long> previousConvolution;
    for (long long total = -Window; total <= Window; ++total)
    {
      std::optional<long long> least;
      for (long long x = -4 * Window; x <= 4 * Window; ++x)
      {
        const std::optional<long long> first = CostAt(a, x);
        const std::optional<long long> second = CostAt(b, total - x);
        if (first && second && (!least || *first + *second < *least))
        {
          least = *first + *second;
        }
      }
      ASSERT_EQ(least.has_value(), InRange(convolution, total)) << trial << " at " << total;
      if (!least)
      {
        previous.reset();
        continue;
      }
      const std::optional<long long> value = CostAt(convolution, total);
      if (previous)
      {
        EXPECT_EQ(*value - *previousConvolution, *least - *previous) << trial << " at " << total;
      }
      const auto [x, y] = ags::SplitOptimally(a, b, total);
      EXPECT_EQ(x + y, total) << trial;
      ASSERT_TRUE(CostAt(a, x) && CostAt(b, y)) << trial << " split " << x << " + " << y;
      EXPECT_EQ(*CostAt(a, x) + *CostAt(b, y), *least) << trial << " at " << total;
      previous = least;
      previousConvolution = value;
    }
  }
}

} // namespace
