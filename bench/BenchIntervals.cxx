// SPDX-License-Identifier: GPL-3.0-or-later
// The interval assignment on many small components, as a large model gives: map-like
// faces (4 counts, a + b = c and b + d = c), equal chains (4 counts all equal, the
// rectilinear case) and parity (3 counts and a spoke k, a + b + c = 2k). Prints a Markdown
// table: SolveIntervals (closed forms, search, GLPK for the rest) against
// SolveIntervalsByMilp (GLPK for every component with an equality).
// Usage: BenchIntervals [components] [repetitions]
#include "BenchTiming.h"
#include "IntervalAssignment.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <random>
#include <string>
#include <vector>

namespace
{
using ags::bench::MedianSeconds;

using ComponentBuilder = std::function<void(ags::IntervalProblem&, std::mt19937&)>;

/// sum coefficient * x == 0 over (offset from `first`, coefficient) pairs.
ags::IntervalEquality Equality(
  std::size_t first, const std::vector<std::pair<std::size_t, int>>& terms)
{
  ags::IntervalEquality equality;
  for (const auto& term : terms)
  {
    equality.terms.push_back({ first + term.first, term.second });
  }
  return equality;
}

/// Adds `count` counts with targets in [1, 20] and weight 1, and returns the first's index.
std::size_t AddCounts(ags::IntervalProblem& problem, std::mt19937& random, int count)
{
  std::uniform_real_distribution<double> target(1.0, 20.0);
  const std::size_t first = problem.variables.size();
  for (int i = 0; i < count; ++i)
  {
    ags::IntervalVariable variable;
    variable.target = target(random);
    problem.variables.push_back(variable);
  }
  return first;
}

void AddMapFace(ags::IntervalProblem& problem, std::mt19937& random)
{
  const std::size_t first = AddCounts(problem, random, 4);
  problem.equalities.push_back(Equality(first, { { 0, 1 }, { 1, 1 }, { 2, -1 } }));
  problem.equalities.push_back(Equality(first, { { 1, 1 }, { 3, 1 }, { 2, -1 } }));
}

void AddEqualChain(ags::IntervalProblem& problem, std::mt19937& random)
{
  const std::size_t first = AddCounts(problem, random, 4);
  for (std::size_t i = 0; i < 3; ++i)
  {
    problem.equalities.push_back(Equality(first, { { i, 1 }, { i + 1, -1 } }));
  }
}

void AddParity(ags::IntervalProblem& problem, std::mt19937& random)
{
  const std::size_t first = AddCounts(problem, random, 4);
  problem.variables.back().weight = 0.0; // the spoke
  problem.equalities.push_back(Equality(first, { { 0, 1 }, { 1, 1 }, { 2, 1 }, { 3, -2 } }));
}

} // namespace

int main(int argc, char** argv)
{
  const int components = argc > 1 ? std::atoi(argv[1]) : 45000;
  const int repetitions = argc > 2 ? std::atoi(argv[2]) : 5;
  const std::vector<std::pair<std::string, ComponentBuilder>> cases{
    { "map faces (a + b = c, b + d = c)", AddMapFace },
    { "equal chains (a = b = c = d)", AddEqualChain },
    { "parity (a + b + c = 2k)", AddParity },
  };
  std::printf("%d components each, median of %d runs (the MILP alone: one run)\n\n", components,
    repetitions);
  std::printf("| components | GLPK solved | SolveIntervals (ms) | µs per component | "
              "SolveIntervalsByMilp (ms) |\n");
  std::printf("|---|---:|---:|---:|---:|\n");
  for (const auto& benchCase : cases)
  {
    std::mt19937 random(1);
    ags::IntervalProblem problem;
    for (int c = 0; c < components; ++c)
    {
      benchCase.second(problem, random);
    }
    ags::IntervalSolution fast;
    ags::IntervalSolution milp;
    const double fastSeconds =
      MedianSeconds(repetitions, [&] { fast = ags::SolveIntervals(problem); });
    const double milpSeconds = MedianSeconds(1, [&] { milp = ags::SolveIntervalsByMilp(problem); });
    if (std::abs(fast.objective - milp.objective) > 1e-9 * std::max(1.0, milp.objective))
    {
      std::fprintf(stderr, "%s: objectives differ, %.12g against %.12g by the MILP\n",
        benchCase.first.c_str(), fast.objective, milp.objective);
      return 1;
    }
    std::printf("| %s | %zu of %zu | %.1f | %.2f | %.1f |\n", benchCase.first.c_str(),
      fast.milpComponentCount, fast.componentCount, 1e3 * fastSeconds,
      1e6 * fastSeconds / static_cast<double>(fast.componentCount), 1e3 * milpSeconds);
  }
  return 0;
}
