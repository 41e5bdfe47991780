// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file IntervalAssignment.h
 * @brief Integer interval assignment (paper 7: the element counts of the virtual topology),
 * solved exactly as a mixed-integer linear program with GLPK.
 *
 * The problem is deliberately general, so that whole models (faces sharing edges), frozen
 * edges and any primitive fit without a new solver: integer variables with bounds, each
 * with a target and a weight, and linear equalities with integer coefficients. Edges of
 * the virtual topology are variables with a target (length / size) and a weight; a map
 * face's opposite sides give one equality each; a polygon primitive's spokes are
 * auxiliary variables of weight 0; a frozen edge has lower == upper.
 *
 * The objective is the weighted absolute deviation sum_v weight_v |x_v - target_v|,
 * linearised with two continuous deviation variables per weighted variable (and one valid
 * cut per fractional target, which makes the relaxation exact for each term alone). Variables
 * that no equality links form their own components; the problem is split into
 * independent components (union-find over the equalities) and each is solved on its own,
 * so that large faces stay fast.
 *
 * Most components never reach GLPK: a variable alone takes the integer nearest its target,
 * variables all forced equal (x_a - x_b = 0 chains, the rectilinear case) take the weighted
 * median of their targets, a network (chains of maps: IntervalFlow.h) is reduced and
 * solved as a minimum-cost flow, and a small component is searched exhaustively (branch
 * and bound on the variables, the others following from the equalities). The MILP gets
 * what the search cannot settle within a small budget. Every path gives the exact optimum.
 */
#ifndef ags_IntervalAssignment_h
#define ags_IntervalAssignment_h

#include "InputError.h"
#include "Progress.h"

#include <cstddef>
#include <string>
#include <utility>
#include <limits>
#include <vector>

namespace ags
{

struct IntervalVariable
{
  double target = 1.0; ///< the count it should have (length / size); need not be integral
  double weight = 1.0; ///< objective weight of |x - target|; 0 for auxiliary variables
  int lower = 1;
  int upper = std::numeric_limits<int>::max();
};

struct IntervalTerm
{
  std::size_t variable = 0;
  int coefficient = 1;
};

/// sum of coefficient * x over the terms == rhs.
struct IntervalEquality
{
  std::vector<IntervalTerm> terms;
  int rhs = 0;
};

struct IntervalProblem
{
  std::vector<IntervalVariable> variables;
  std::vector<IntervalEquality> equalities;
};

struct IntervalSolution
{
  std::vector<int> counts;      ///< one per variable
  double objective = 0.0;       ///< sum of weight |count - target|
  std::size_t componentCount = 0;
  std::size_t milpComponentCount = 0; ///< the components that GLPK solved
};

/// Solves the problem exactly (to GLPK's integrality tolerance; ties broken the same way on
/// every run). Throws InputError for malformed input (a term naming a variable that does
/// not exist, lower > upper, a non-finite target, a negative or non-finite weight) and when
/// a component is infeasible: the message names the component's variables through
/// `variableName` (e.g. "the split line in input cell 12 (frozen at 7)") and its equalities
/// through `equalityName` (e.g. "opposite sides of virtual face 3"), at most 10 of each.
/// Throws ComponentTooLargeForMilp where a component that is not a network is too large for
/// GLPK. Reports progress every few hundred components (one component is solved in one go);
/// throws Aborted when `progress` asks to stop.
/// Thrown by SolveIntervals for a component that is not a network (a polygon primitive's
/// spokes among a chain of maps) and has more than MaxMilpVariables counts: GLPK's simplex
/// alone takes minutes there (a 10^6-vertex skyline's component of 795,956 counts with seven
/// triangle primitives: 1,000 iterations in 193 s). `equalities` are the component's.
struct ComponentTooLargeForMilp : InputError
{
  ComponentTooLargeForMilp(const std::string& message, std::vector<std::size_t> equalities_)
    : InputError(message)
    , equalities(std::move(equalities_))
  {
  }
  std::vector<std::size_t> equalities;
};

/// The most counts of a component that is not a network that GLPK is given.
constexpr std::size_t MaxMilpVariables = 20000;

IntervalSolution SolveIntervals(const IntervalProblem& problem,
  const ItemNamer& variableName = {}, const ItemNamer& equalityName = {},
  const ProgressCallback& progress = {});

/// The same, with every component that has an equality given to GLPK: no closed form for
/// chains, no search. For tests and measurements; the objective is the same.
IntervalSolution SolveIntervalsByMilp(const IntervalProblem& problem,
  const ItemNamer& variableName = {}, const ItemNamer& equalityName = {},
  const ProgressCallback& progress = {});

/// Frees what the MILP solver (GLPK) keeps for the calling thread: a thread that solved
/// intervals calls it before it ends, or that memory is lost with it.
void ReleaseSolverMemory();

} // namespace ags

#endif
