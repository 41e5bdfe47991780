// SPDX-License-Identifier: GPL-3.0-or-later
// The interval assignment: on small random problems both the fast paths and the MILP alone
// reach the optimum that enumerating every assignment finds (and agree with it on which
// problems have none); frozen counts stay; an infeasible component is named; equal chains
// take the weighted median; components are counted; malformed input is refused.
#include "IntervalAssignment.h"

#include <gtest/gtest.h>

#include <optional>
#include <random>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace
{
using ags::IntervalEquality;
using ags::IntervalProblem;
using ags::IntervalSolution;
using ags::IntervalVariable;

constexpr double NaN = std::numeric_limits<double>::quiet_NaN();
constexpr double Infinity = std::numeric_limits<double>::infinity();
constexpr int Unbounded = std::numeric_limits<int>::max();

using Solver = std::function<IntervalSolution(const IntervalProblem&)>;

/// Both ways of solving, named for the failure messages.
const std::vector<std::pair<std::string, Solver>> Solvers{
  { "SolveIntervals", [](const IntervalProblem& p) { return ags::SolveIntervals(p); } },
  { "SolveIntervalsByMilp", [](const IntervalProblem& p) { return ags::SolveIntervalsByMilp(p); } },
};

IntervalVariable Variable(double target, double weight = 1.0, int lower = 1, int upper = Unbounded)
{
  IntervalVariable variable;
  variable.target = target;
  variable.weight = weight;
  variable.lower = lower;
  variable.upper = upper;
  return variable;
}

IntervalVariable Frozen(int count, double target)
{
  return Variable(target, 1.0, count, count);
}

/// sum coefficient * x == rhs, from (variable, coefficient) pairs.
IntervalEquality Equality(const std::vector<std::pair<std::size_t, int>>& terms, int rhs = 0)
{
  IntervalEquality equality;
  for (const auto& term : terms)
  {
    equality.terms.push_back({ term.first, term.second });
  }
  equality.rhs = rhs;
  return equality;
}

double Objective(const IntervalProblem& problem, const std::vector<int>& counts)
{
  double sum = 0.0;
  for (std::size_t v = 0; v < problem.variables.size(); ++v)
  {
    sum += problem.variables[v].weight * std::abs(counts[v] - problem.variables[v].target);
  }
  return sum;
}

/// Whether the counts are within their bounds and satisfy every equality, without the
/// message: the enumeration calls it for every assignment.
bool Holds(const IntervalProblem& problem, const std::vector<int>& counts)
{
  for (std::size_t v = 0; v < counts.size(); ++v)
  {
    if (counts[v] < problem.variables[v].lower || counts[v] > problem.variables[v].upper)
    {
      return false;
    }
  }
  for (const IntervalEquality& equality : problem.equalities)
  {
    long long sum = 0;
    for (const auto& term : equality.terms)
    {
      sum += static_cast<long long>(term.coefficient) * counts[term.variable];
    }
    if (sum != equality.rhs)
    {
      return false;
    }
  }
  return true;
}

::testing::AssertionResult Satisfies(const IntervalProblem& problem, const std::vector<int>& counts)
{
  if (counts.size() != problem.variables.size())
  {
    return ::testing::AssertionFailure() << counts.size() << " counts for "
                                         << problem.variables.size() << " variables";
  }
  for (std::size_t v = 0; v < counts.size(); ++v)
  {
    if (counts[v] < problem.variables[v].lower || counts[v] > problem.variables[v].upper)
    {
      return ::testing::AssertionFailure() << "count " << counts[v] << " of variable " << v
                                           << " is outside [" << problem.variables[v].lower
                                           << ", " << problem.variables[v].upper << "]";
    }
  }
  for (std::size_t e = 0; e < problem.equalities.size(); ++e)
  {
    long long sum = 0;
    for (const auto& term : problem.equalities[e].terms)
    {
      sum += static_cast<long long>(term.coefficient) * counts[term.variable];
    }
    if (sum != problem.equalities[e].rhs)
    {
      return ::testing::AssertionFailure() << "equality " << e << " gives " << sum
                                           << " instead of " << problem.equalities[e].rhs;
    }
  }
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult Contains(const std::string& text, const std::string& part)
{
  if (text.find(part) != std::string::npos)
  {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << "\"" << text << "\" does not contain \"" << part << "\"";
}

/// The message of the InputError that `solve` throws; a test failure when it does not.
std::string ErrorOf(const std::function<void()>& solve)
{
  try
  {
    solve();
  }
  catch (const ags::InputError& error)
  {
    return error.what();
  }
  ADD_FAILURE() << "the problem was accepted";
  return {};
}

/// The least objective over every assignment within the (finite) bounds, or infinity when
/// none satisfies the equalities.
double EnumeratedOptimum(const IntervalProblem& problem)
{
  std::vector<int> counts;
  for (const auto& variable : problem.variables)
  {
    counts.push_back(variable.lower);
  }
  double best = Infinity;
  while (true)
  {
    if (Holds(problem, counts))
    {
      best = std::min(best, Objective(problem, counts));
    }
    std::size_t v = 0;
    for (; v < counts.size() && counts[v] == problem.variables[v].upper; ++v)
    {
      counts[v] = problem.variables[v].lower;
    }
    if (v == counts.size())
    {
      return best;
    }
    ++counts[v];
  }
}

/// 2 to 6 variables with bounds in 1..8 (some frozen), targets in [0, 9.5] (some on
/// integers and halves, for ties), weights in [0.1, 3] (some 0), and 1 to 3 equalities:
/// random ones with coefficients in {-2, -1, 1, 2} (mostly satisfied by a random point
/// within the bounds), parity-like ones a + b + c - 2k = 0 with k of weight 0, map-like ones
/// a + b - c = 0 and equal pairs a - b = 0.
IntervalProblem RandomProblem(std::mt19937& random)
{
  auto integer = [&random](int low, int high) {
    return std::uniform_int_distribution<int>(low, high)(random);
  };
  auto real = [&random](double low, double high) {
    return std::uniform_real_distribution<double>(low, high)(random);
  };
  IntervalProblem problem;
  const int variableCount = integer(2, 6);
  for (int v = 0; v < variableCount; ++v)
  {
    int lower = integer(1, 8);
    int upper = integer(1, 8);
    if (lower > upper)
    {
      std::swap(lower, upper);
    }
    if (integer(0, 5) == 0)
    {
      upper = lower;
    }
    double target = real(0.0, 9.5);
    if (integer(0, 3) == 0)
    {
      target = std::round(2.0 * target) / 2.0;
    }
    const double weight = integer(0, 9) == 0 ? 0.0 : real(0.1, 3.0);
    problem.variables.push_back(Variable(target, weight, lower, upper));
  }
  std::vector<std::size_t> order(variableCount);
  for (std::size_t v = 0; v < order.size(); ++v)
  {
    order[v] = v;
  }
  const int equalityCount = integer(1, 3);
  for (int e = 0; e < equalityCount; ++e)
  {
    std::shuffle(order.begin(), order.end(), random);
    const int kind = integer(0, 3);
    if (kind == 1 && variableCount >= 3)
    {
      // Parity: the last of the shuffled variables is the auxiliary k.
      IntervalVariable& auxiliary = problem.variables[order.back()];
      auxiliary.weight = 0.0;
      auxiliary.lower = 1;
      auxiliary.upper = 8;
      IntervalEquality parity;
      for (std::size_t i = 0; i + 1 < order.size() && i < 3; ++i)
      {
        parity.terms.push_back({ order[i], 1 });
      }
      parity.terms.push_back({ order.back(), -2 });
      problem.equalities.push_back(parity);
    }
    else if (kind == 2 && variableCount >= 3)
    {
      problem.equalities.push_back(
        Equality({ { order[0], 1 }, { order[1], 1 }, { order[2], -1 } }));
    }
    else if (kind == 3)
    {
      problem.equalities.push_back(Equality({ { order[0], 1 }, { order[1], -1 } }));
    }
    else
    {
      static const int Coefficients[] = { -2, -1, 1, 2 };
      IntervalEquality equality;
      const int termCount = integer(2, std::min(4, variableCount));
      int rhs = 0;
      for (int t = 0; t < termCount; ++t)
      {
        const IntervalVariable& variable = problem.variables[order[t]];
        const int coefficient = Coefficients[integer(0, 3)];
        equality.terms.push_back({ order[t], coefficient });
        rhs += coefficient * integer(variable.lower, variable.upper);
      }
      equality.rhs = rhs + (integer(0, 3) == 0 ? integer(-2, 2) : 0);
      problem.equalities.push_back(equality);
    }
  }
  return problem;
}

TEST(IntervalAssignment, RandomSmallProblemsReachTheEnumeratedOptimum)
{
  int feasible = 0;
  int infeasible = 0;
  for (unsigned seed = 1; seed <= 1000; ++seed)
  {
    std::mt19937 random(seed);
    const IntervalProblem problem = RandomProblem(random);
    const double optimum = EnumeratedOptimum(problem);
    (optimum == Infinity ? infeasible : feasible)++;
    for (const auto& solver : Solvers)
    {
      SCOPED_TRACE(solver.first + " on the problem of seed " + std::to_string(seed));
      if (optimum == Infinity)
      {
        EXPECT_THROW(solver.second(problem), ags::InputError);
        continue;
      }
      const IntervalSolution solution = solver.second(problem);
      EXPECT_TRUE(Satisfies(problem, solution.counts));
      EXPECT_NEAR(solution.objective, optimum, 1e-9);
      EXPECT_NEAR(solution.objective, Objective(problem, solution.counts), 1e-12);
    }
  }
  EXPECT_GE(feasible, 300);
  EXPECT_GE(infeasible, 300);
}

/// 3 to 8 counts near a random point in 1..30, most unbounded above, and 1 to 4 equalities
/// that the point satisfies: random ones with coefficients in {-2, -1, 1, 2}, map-like ones
/// a + b - c = r and parity-like ones a + b + c - 2k = r with k of weight 0.
IntervalProblem RandomUnboundedProblem(std::mt19937& random)
{
  auto integer = [&random](int low, int high) {
    return std::uniform_int_distribution<int>(low, high)(random);
  };
  IntervalProblem problem;
  std::vector<int> point;
  const int variableCount = integer(3, 8);
  for (int v = 0; v < variableCount; ++v)
  {
    point.push_back(integer(1, 30));
    const double target = point.back() + std::uniform_real_distribution<double>(-4.0, 4.0)(random);
    const double weight = std::uniform_real_distribution<double>(0.2, 2.0)(random);
    problem.variables.push_back(Variable(target, weight, 1, integer(0, 4) == 0 ? 40 : Unbounded));
  }
  std::vector<std::size_t> order(variableCount);
  for (std::size_t v = 0; v < order.size(); ++v)
  {
    order[v] = v;
  }
  const int equalityCount = integer(1, 4);
  for (int e = 0; e < equalityCount; ++e)
  {
    std::shuffle(order.begin(), order.end(), random);
    IntervalEquality equality;
    const int kind = integer(0, 2);
    if (kind == 0)
    {
      static const int Coefficients[] = { -2, -1, 1, 2 };
      for (int t = 0, termCount = integer(2, std::min(4, variableCount)); t < termCount; ++t)
      {
        equality.terms.push_back({ order[t], Coefficients[integer(0, 3)] });
      }
    }
    else if (kind == 1)
    {
      equality = Equality({ { order[0], 1 }, { order[1], 1 }, { order[2], -1 } });
    }
    else
    {
      problem.variables[order[0]].weight = 0.0;
      equality = Equality({ { order[1], 1 }, { order[2], 1 }, { order[0], -2 } });
      if (variableCount > 3)
      {
        equality.terms.push_back({ order[3], 1 });
      }
    }
    for (const auto& term : equality.terms)
    {
      equality.rhs += term.coefficient * point[term.variable];
    }
    problem.equalities.push_back(equality);
  }
  return problem;
}

TEST(IntervalAssignment, RandomUnboundedProblemsGetTheSameOptimumBothWays)
{
  // Seed 157's parity kept GLPK's branch and bound diving for ever before the counts were
  // bounded near the relaxation; about a fifth of the problems exceed the search's budget.
  for (unsigned seed = 1; seed <= 1000; ++seed)
  {
    SCOPED_TRACE("the problem of seed " + std::to_string(seed));
    std::mt19937 random(seed);
    const IntervalProblem problem = RandomUnboundedProblem(random);
    IntervalSolution fast;
    IntervalSolution milp;
    ASSERT_NO_THROW(fast = ags::SolveIntervals(problem));
    ASSERT_NO_THROW(milp = ags::SolveIntervalsByMilp(problem));
    EXPECT_TRUE(Satisfies(problem, fast.counts));
    EXPECT_TRUE(Satisfies(problem, milp.counts));
    EXPECT_NEAR(fast.objective, milp.objective, 1e-9 * std::max(1.0, milp.objective));
  }
}

TEST(IntervalAssignment, WhatTheSearchCannotSettleGoesToGlpk)
{
  // x0 = 5000 x1 with both targets at 1: the search would try 5000 values of x0.
  IntervalProblem problem;
  problem.variables = { Variable(1.0), Variable(1.0) };
  problem.equalities = { Equality({ { 0, 1 }, { 1, -5000 } }) };
  IntervalSolution solution = ags::SolveIntervals(problem);
  EXPECT_EQ(solution.counts, (std::vector<int>{ 5000, 1 }));
  EXPECT_EQ(solution.milpComponentCount, 1u);

  // 2 x0 - 2 x1 = 1 has no integer solution: the common divisor tells.
  problem.equalities = { Equality({ { 0, 2 }, { 1, -2 } }, 1) };
  for (const auto& solver : Solvers)
  {
    SCOPED_TRACE(solver.first);
    EXPECT_TRUE(Contains(ErrorOf([&] { solver.second(problem); }), "variable 0 and variable 1"));
  }
}

TEST(IntervalAssignment, EqualitiesWithNoIntegerSolutionTogetherAreInfeasible)
{
  // x = y and x + y - 2z = 1 give 2x - 2z = 1, which no single equality shows. The counts
  // are unbounded: bounded near the relaxation, branch and bound proves it.
  IntervalProblem problem;
  problem.variables = { Variable(1.0), Variable(1.0), Variable(1.0) };
  problem.equalities = { Equality({ { 0, 1 }, { 1, -1 } }),
    Equality({ { 0, 1 }, { 1, 1 }, { 2, -2 } }, 1) };
  for (const auto& solver : Solvers)
  {
    SCOPED_TRACE(solver.first);
    EXPECT_TRUE(Contains(ErrorOf([&] { solver.second(problem); }),
      "no integer counts within the bounds of variable 0, variable 1 and variable 2 satisfy "
      "equality 0 and equality 1"));
  }

  // With ten more equalities 2x + 2a - 2b - 2c = 0 the bound is too wide to use, and branch
  // and bound stops at its limit.
  for (std::size_t extra = 0; extra < 10; ++extra)
  {
    const std::size_t first = problem.variables.size();
    problem.variables.insert(problem.variables.end(), 3, Variable(4.0));
    problem.equalities.push_back(
      Equality({ { 0, 2 }, { first, 2 }, { first + 1, -2 }, { first + 2, -2 } }));
  }
  for (const auto& solver : Solvers)
  {
    SCOPED_TRACE(solver.first);
    EXPECT_TRUE(Contains(ErrorOf([&] { solver.second(problem); }),
      "within 100000 steps of branch and bound"));
  }
}

TEST(IntervalAssignment, FrozenCountsAreKept)
{
  IntervalProblem problem;
  problem.variables = {
    Frozen(5, 3.0), Variable(2.2), Variable(2.6), // x0 = x1 + x2 with x0 frozen above its target
    Frozen(4, 10.0),                              // alone
    Frozen(6, 2.0), Variable(9.0, 5.0),           // an equal chain
  };
  problem.equalities = { Equality({ { 0, 1 }, { 1, -1 }, { 2, -1 } }),
    Equality({ { 4, 1 }, { 5, -1 } }) };
  for (const auto& solver : Solvers)
  {
    SCOPED_TRACE(solver.first);
    const IntervalSolution solution = solver.second(problem);
    EXPECT_EQ(solution.counts, (std::vector<int>{ 5, 2, 3, 4, 6, 6 }));
    EXPECT_NEAR(solution.objective, 2.0 + 0.2 + 0.4 + 6.0 + 4.0 + 15.0, 1e-12);
  }
}

TEST(IntervalAssignment, ContradictingFrozenCountsNameTheirComponent)
{
  IntervalProblem problem;
  problem.variables = { Variable(3.0), Frozen(7, 7.0), Frozen(5, 5.0) };
  problem.equalities = { Equality({ { 1, 1 }, { 2, -1 } }) };
  const std::vector<std::string> names{ "edge Z", "edge A (frozen at 7)", "edge B (frozen at 5)" };
  const ags::ItemNamer variableName = [&names](std::size_t v) { return names.at(v); };
  const ags::ItemNamer equalityName = [](std::size_t e) {
    return "opposite sides of virtual face " + std::to_string(e + 3);
  };
  for (const auto& solve : { ags::SolveIntervals, ags::SolveIntervalsByMilp })
  {
    const std::string message = ErrorOf([&] { solve(problem, variableName, equalityName, {}); });
    EXPECT_TRUE(Contains(message, "edge A (frozen at 7) and edge B (frozen at 5)"));
    EXPECT_TRUE(Contains(message, "opposite sides of virtual face 3"));
    EXPECT_FALSE(Contains(message, "edge Z")) << "it names a variable of another component";
  }
  // Without namers: the default names.
  const std::string message = ErrorOf([&] { ags::SolveIntervals(problem); });
  EXPECT_TRUE(Contains(message, "variable 1 and variable 2"));
  EXPECT_TRUE(Contains(message, "equality 0"));
}

TEST(IntervalAssignment, AParityThatCannotHoldIsInfeasible)
{
  // 1 + 1 + 1 = 2k: the relaxation has k = 1.5, branch and bound (or the search) none.
  IntervalProblem problem;
  problem.variables = { Frozen(1, 1.0), Frozen(1, 1.0), Frozen(1, 1.0), Variable(1.0, 0.0) };
  problem.equalities = { Equality({ { 0, 1 }, { 1, 1 }, { 2, 1 }, { 3, -2 } }) };
  for (const auto& solver : Solvers)
  {
    SCOPED_TRACE(solver.first);
    const std::string message = ErrorOf([&] { solver.second(problem); });
    EXPECT_TRUE(Contains(message, "variable 0, variable 1, variable 2 and variable 3"));
  }
  // With one count free, k takes the rest: 1 + 1 + 2 = 2 * 2.
  problem.variables[2] = Variable(1.2);
  for (const auto& solver : Solvers)
  {
    SCOPED_TRACE(solver.first);
    EXPECT_EQ(solver.second(problem).counts, (std::vector<int>{ 1, 1, 2, 2 }));
  }
}

TEST(IntervalAssignment, LongNameListsAreShortened)
{
  // A chain of 15 variables, frozen at 1 at one end and at 2 at the other.
  IntervalProblem problem;
  for (int v = 0; v < 15; ++v)
  {
    problem.variables.push_back(v == 0 ? Frozen(1, 1.0) : v == 14 ? Frozen(2, 2.0) : Variable(1.5));
  }
  for (std::size_t v = 0; v + 1 < 15; ++v)
  {
    problem.equalities.push_back(Equality({ { v, 1 }, { v + 1, -1 } }));
  }
  for (const auto& solver : Solvers)
  {
    SCOPED_TRACE(solver.first);
    const std::string message = ErrorOf([&] { solver.second(problem); });
    EXPECT_TRUE(Contains(message, "variable 8, variable 9 and 5 more"));
    EXPECT_TRUE(Contains(message, "equality 9 and 4 more"));
    EXPECT_FALSE(Contains(message, "variable 12"));
  }
}

TEST(IntervalAssignment, AnEqualChainTakesTheWeightedMedian)
{
  // Targets 1, 2, 10, 11 with weights 1, 1, 1, 5: the median is 11, the mean would be 8.5.
  IntervalProblem problem;
  problem.variables = { Variable(1.0), Variable(2.0), Variable(10.0), Variable(11.0, 5.0) };
  problem.equalities = { Equality({ { 0, 1 }, { 1, -1 } }), Equality({ { 2, 1 }, { 1, -1 } }),
    Equality({ { 3, 2 }, { 2, -2 } }) }; // written either way round, and doubled
  IntervalSolution solution = ags::SolveIntervals(problem);
  EXPECT_EQ(solution.counts, (std::vector<int>{ 11, 11, 11, 11 }));
  EXPECT_NEAR(solution.objective, 20.0, 1e-12);
  EXPECT_EQ(solution.milpComponentCount, 0u);
  EXPECT_NEAR(ags::SolveIntervalsByMilp(problem).objective, 20.0, 1e-12);

  // Clamped to the intersection of the bounds.
  problem.variables[1].upper = 8;
  EXPECT_EQ(ags::SolveIntervals(problem).counts, (std::vector<int>{ 8, 8, 8, 8 }));

  // Targets 2.4, 7.9, 3.1 with weights 3, 1, 1: the median is 2.4, yet 3 costs less than 2.
  problem.variables = { Variable(2.4, 3.0), Variable(7.9), Variable(3.1) };
  problem.equalities = { Equality({ { 0, 1 }, { 1, -1 } }), Equality({ { 1, 1 }, { 2, -1 } }) };
  solution = ags::SolveIntervals(problem);
  EXPECT_EQ(solution.counts, (std::vector<int>{ 3, 3, 3 }));
  EXPECT_NEAR(solution.objective, 1.8 + 4.9 + 0.1, 1e-12);

  // 40 variables, too many for the search: the closed form, against every count in 0..20.
  problem = {};
  for (int v = 0; v < 40; ++v)
  {
    problem.variables.push_back(Variable(0.5 * v + 0.1, 1.0 + (v % 3), 0));
    if (v > 0)
    {
      problem.equalities.push_back(
        Equality({ { static_cast<std::size_t>(v - 1), 1 }, { static_cast<std::size_t>(v), -1 } }));
    }
  }
  double best = Infinity;
  for (int count = 0; count <= 20; ++count)
  {
    best = std::min(best, Objective(problem, std::vector<int>(40, count)));
  }
  solution = ags::SolveIntervals(problem);
  EXPECT_TRUE(Satisfies(problem, solution.counts));
  EXPECT_NEAR(solution.objective, best, 1e-9);
  EXPECT_EQ(solution.milpComponentCount, 0u);
  EXPECT_NEAR(ags::SolveIntervalsByMilp(problem).objective, best, 1e-9);
}

TEST(IntervalAssignment, ComponentsAreCounted)
{
  IntervalProblem problem;
  problem.variables.assign(10, Variable(3.3));
  problem.equalities = {
    Equality({ { 0, 1 }, { 1, 1 }, { 2, -1 } }), // {0, 1, 2}
    Equality({ { 3, 1 }, { 4, -1 } }),           // {3, 4}
    Equality({ { 5, 1 }, { 5, -1 } }),           // cancels: 5 stays alone
    Equality({ { 6, 1 }, { 7, 1 }, { 8, -1 } }), // {6, 7, 8, 9}
    Equality({ { 9, 1 }, { 8, -1 } }),
  };
  for (const auto& solver : Solvers)
  {
    SCOPED_TRACE(solver.first);
    const IntervalSolution solution = solver.second(problem);
    EXPECT_EQ(solution.componentCount, 4u);
    EXPECT_TRUE(Satisfies(problem, solution.counts));
  }
  EXPECT_EQ(ags::SolveIntervalsByMilp(problem).milpComponentCount, 3u);

  problem.equalities.clear();
  EXPECT_EQ(ags::SolveIntervals(problem).componentCount, 10u);
  // Alone, each takes the nearest count within its bounds, halves up.
  problem.variables = { Variable(2.5), Variable(0.2), Variable(7.49, 1.0, 1, 5),
    Variable(0.49999999999999994, 1.0, -3) };
  EXPECT_EQ(ags::SolveIntervals(problem).counts, (std::vector<int>{ 3, 1, 5, 0 }));

  const IntervalSolution empty = ags::SolveIntervals({});
  EXPECT_EQ(empty.componentCount, 0u);
  EXPECT_TRUE(empty.counts.empty());
  EXPECT_EQ(empty.objective, 0.0);
}

TEST(IntervalAssignment, MalformedInputIsRefused)
{
  const ags::ItemNamer variableName = [](std::size_t v) { return "edge " + std::to_string(v); };
  const ags::ItemNamer equalityName = [](std::size_t e) { return "face " + std::to_string(e); };
  auto errorOf = [&](const IntervalProblem& problem) {
    return ErrorOf([&] { ags::SolveIntervals(problem, variableName, equalityName); });
  };
  IntervalProblem problem;
  problem.variables = { Variable(2.0), Variable(3.0) };
  problem.equalities = { Equality({ { 0, 1 }, { 1, -1 } }), Equality({ { 0, 1 }, { 5, -1 } }) };
  EXPECT_TRUE(Contains(errorOf(problem), "face 1 names variable 5, but there are only 2"));

  problem.equalities = { Equality({ { 0, 1 }, { 1, -1 }, { 0, -1 }, { 1, 1 } }, 2) };
  EXPECT_TRUE(Contains(errorOf(problem), "face 0 cannot hold"));

  problem.equalities.clear();
  const std::vector<std::pair<IntervalVariable, std::string>> badVariables{
    { Variable(2.0, 1.0, 5, 4), "edge 1 has its lower bound 5 above its upper bound 4" },
    { Variable(NaN), "edge 1 has a non-finite target" },
    { Variable(Infinity), "edge 1 has a non-finite target" },
    { Variable(-Infinity), "edge 1 has a non-finite target" },
    { Variable(2.0, -1.0), "edge 1 has weight -1" },
    { Variable(2.0, NaN), "edge 1 has weight" },
    { Variable(2.0, Infinity), "edge 1 has weight" },
  };
  for (const auto& bad : badVariables)
  {
    problem.variables[1] = bad.first;
    EXPECT_TRUE(Contains(errorOf(problem), bad.second));
  }
}

TEST(IntervalAssignment, ALargeComponentOfSumsEqualToSums)
{
  // 300 variables with counts near a random point, joined by 200 equalities
  // x_a + x_b = x_c + x_d that the point satisfies: one large component for GLPK, which
  // without its chord cuts branches for minutes. The point is feasible, so the optimum
  // costs no more than it.
  std::mt19937 random(5);
  std::uniform_int_distribution<int> count(1, 12);
  std::uniform_int_distribution<std::size_t> pick(0, 299);
  std::uniform_real_distribution<double> noise(-0.7, 0.7);
  std::vector<int> point(300);
  IntervalProblem problem;
  for (int& value : point)
  {
    value = count(random);
    problem.variables.push_back(Variable(value + noise(random), 0.5 + noise(random) + 0.7));
  }
  while (problem.equalities.size() < 200)
  {
    const std::size_t a = pick(random), b = pick(random), c = pick(random), d = pick(random);
    if (a != b && c != d && a != c && a != d && b != c && b != d &&
      point[a] + point[b] == point[c] + point[d])
    {
      problem.equalities.push_back(Equality({ { a, 1 }, { b, 1 }, { c, -1 }, { d, -1 } }));
    }
  }
  const IntervalSolution solution = ags::SolveIntervals(problem);
  EXPECT_TRUE(Satisfies(problem, solution.counts));
  EXPECT_LE(solution.objective, Objective(problem, point) + 1e-9);
  EXPECT_GE(solution.milpComponentCount, 1u);
  EXPECT_EQ(ags::SolveIntervals(problem).counts, solution.counts) << "not the same twice";
}

TEST(IntervalAssignment, ATargetARoundingErrorFromAHalfIsSolved)
{
  // Two sides of a primitive on a 1,000-bar skyline: the target 0.49999999999999983 (an
  // edge's length over the element size) once gave GLPK a cut of slope 3e-16, and it
  // called the component infeasible.
  ags::IntervalProblem problem;
  for (const auto& [target, weight] : { std::pair{ 0.49999999999999983, 2.0000000000000009 },
         { 0.31622776601683789, 3.16227766016838 }, { 1.0, 1.0 }, { 1.0, 1.0 }, { 1.0, 1.0 }, { 1.0, 1.0 } })
  {
    ags::IntervalVariable variable;
    variable.target = target;
    variable.weight = weight;
    problem.variables.push_back(variable);
  }
  problem.equalities.push_back({ { { 0, 1 }, { 1, 1 }, { 2, -1 }, { 3, -1 } }, 0 });
  problem.equalities.push_back({ { { 1, 1 }, { 4, -1 }, { 5, -1 } }, 0 });
  for (const auto solve : { &ags::SolveIntervals, &ags::SolveIntervalsByMilp })
  {
    const ags::IntervalSolution solution = solve(problem, {}, {}, {});
    EXPECT_EQ(solution.counts[0] + solution.counts[1], solution.counts[2] + solution.counts[3]);
    EXPECT_EQ(solution.counts[1], solution.counts[4] + solution.counts[5]);
  }
}

/// Solves by both the fast paths and the MILP alone; the optima must agree (or both be
/// missing). Returns whether there was one.
bool FastPathsReachTheMilpOptimum(const IntervalProblem& problem, const std::string& what)
{
  std::optional<double> fast;
  std::optional<double> milp;
  try
  {
    const IntervalSolution solution = ags::SolveIntervals(problem);
    EXPECT_EQ(solution.milpComponentCount, 0u) << what << ": GLPK was needed";
    for (const IntervalEquality& equality : problem.equalities)
    {
      long long sum = 0;
      for (const ags::IntervalTerm& term : equality.terms)
      {
        sum += static_cast<long long>(term.coefficient) * solution.counts[term.variable];
      }
      EXPECT_EQ(sum, equality.rhs) << what;
    }
    for (std::size_t v = 0; v < problem.variables.size(); ++v)
    {
      EXPECT_GE(solution.counts[v], problem.variables[v].lower) << what;
      EXPECT_LE(solution.counts[v], problem.variables[v].upper) << what;
    }
    fast = solution.objective;
  }
  catch (const ags::InputError&)
  {
  }
  try
  {
    milp = ags::SolveIntervalsByMilp(problem).objective;
  }
  catch (const ags::InputError&)
  {
  }
  EXPECT_EQ(fast.has_value(), milp.has_value()) << what;
  if (fast && milp)
  {
    EXPECT_NEAR(*fast, *milp, 1e-6 * (1.0 + *milp)) << what;
  }
  return fast.has_value();
}

TEST(IntervalAssignment, NetworkComponentsSolvedAsFlowsReachTheMilpOptimum)
{
  // Chains of maps are networks: every count in one or two equalities, with coefficients
  // that a sign per equality makes opposite. Built so here (random signs per equality), with
  // 30-300 counts, past the exact search; the flow and the MILP must agree.
  std::mt19937 random(4242);
  int solvedBoth = 0;
  for (int trial = 0; trial < 60; ++trial)
  {
    const int equalityCount = 5 + trial % 40;
    const int variableCount = 30 + 4 * (trial % 70);
    std::vector<int> sign(static_cast<std::size_t>(equalityCount));
    for (int& s : sign)
    {
      s = random() % 2 ? 1 : -1;
    }
    ags::IntervalProblem problem;
    problem.equalities.resize(static_cast<std::size_t>(equalityCount));
    for (int v = 0; v < variableCount; ++v)
    {
      ags::IntervalVariable variable;
      variable.target = 0.2 + 0.1 * static_cast<double>(random() % 80);
      variable.weight = 1.0 / variable.target;
      variable.lower = 1 + static_cast<int>(random() % 2);
      problem.variables.push_back(variable);
      const int first = static_cast<int>(random() % static_cast<unsigned>(equalityCount));
      const int orientation = random() % 2 ? 1 : -1;
      problem.equalities[static_cast<std::size_t>(first)].terms.push_back(
        { static_cast<std::size_t>(v), orientation * sign[static_cast<std::size_t>(first)] });
      if (random() % 4 != 0)
      {
        const int second = static_cast<int>(random() % static_cast<unsigned>(equalityCount));
        if (second != first)
        {
          problem.equalities[static_cast<std::size_t>(second)].terms.push_back(
            { static_cast<std::size_t>(v), -orientation * sign[static_cast<std::size_t>(second)] });
        }
      }
    }
    solvedBoth += FastPathsReachTheMilpOptimum(problem, "trial " + std::to_string(trial)) ? 1 : 0;
  }
  EXPECT_GT(solvedBoth, 20);
}

TEST(IntervalAssignment, TreesAndCyclesOfMapsReduceToTheMilpOptimum)
{
  // Shaped like the networks of real partitions, which the flow path reduces before the
  // simplex: maps joined in a tree (a split line shared by two), a few extra joins closing
  // cycles, each map with boundary edges (to the ground node) on its sides; some counts
  // bounded or frozen, some equalities with a right-hand side (a frozen sum); and a hub
  // with hundreds of boundary edges, whose merged cost outgrows the reduction's cap.
  std::mt19937 random(777);
  int solved = 0;
  for (int trial = 0; trial < 80; ++trial)
  {
    const int maps = 2 + trial % 60;
    const int hubEdges = trial % 10 == 9 ? 400 : 0;
    IntervalProblem problem;
    problem.equalities.resize(static_cast<std::size_t>(maps));
    auto addCount = [&](int first, int second, int orientation) {
      IntervalVariable variable;
      variable.target = 0.5 + 0.25 * static_cast<double>(random() % 40);
      variable.weight = (random() % 5 == 0 ? 10.0 : 1.0) / variable.target;
      const unsigned bound = random() % 40;
      if (bound == 0)
      {
        variable.lower = variable.upper = 1 + static_cast<int>(random() % 6); // frozen
      }
      else if (bound == 1)
      {
        variable.upper = variable.lower + static_cast<int>(random() % 3);
      }
      const std::size_t v = problem.variables.size();
      problem.variables.push_back(variable);
      problem.equalities[static_cast<std::size_t>(first)].terms.push_back({ v, orientation });
      if (second >= 0)
      {
        problem.equalities[static_cast<std::size_t>(second)].terms.push_back({ v, -orientation });
      }
    };
    for (int m = 1; m < maps; ++m)
    {
      addCount(m, static_cast<int>(random() % static_cast<unsigned>(m)), random() % 2 ? 1 : -1); // the tree
    }
    for (int extra = 0; extra < maps / 8; ++extra)
    {
      const int a = static_cast<int>(random() % static_cast<unsigned>(maps));
      const int b = static_cast<int>(random() % static_cast<unsigned>(maps));
      if (a != b)
      {
        addCount(a, b, random() % 2 ? 1 : -1); // a cycle
      }
    }
    // Boundary edges, so that every map has counts on both of its opposite sides.
    for (int m = 0; m < maps; ++m)
    {
      for (const int orientation : { 1, -1 })
      {
        const auto& terms = problem.equalities[static_cast<std::size_t>(m)].terms;
        const bool sideHasOne = std::any_of(terms.begin(), terms.end(),
          [&](const ags::IntervalTerm& term) { return term.coefficient == orientation; });
        for (unsigned k = (sideHasOne ? 0 : 1) + random() % 2; k > 0; --k)
        {
          addCount(m, -1, orientation);
        }
      }
    }
    for (int k = 0; k < hubEdges; ++k)
    {
      addCount(0, -1, k % 2 ? 1 : -1);
    }
    for (IntervalEquality& equality : problem.equalities)
    {
      if (random() % 25 == 0)
      {
        equality.rhs = static_cast<int>(random() % 5) - 2;
      }
    }
    solved += FastPathsReachTheMilpOptimum(problem, "trial " + std::to_string(trial)) ? 1 : 0;
  }
  EXPECT_GT(solved, 40);
}

} // namespace
