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
 * linearised with two continuous deviation variables per weighted variable. Variables
 * that no equality links form their own components; the problem is split into
 * independent components (union-find over the equalities) and each is solved on its own,
 * so that large faces stay fast.
 */
#ifndef ags_IntervalAssignment_h
#define ags_IntervalAssignment_h

#include "InputError.h"

#include <cstddef>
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
};

/// Solves the problem exactly (to GLPK's integrality tolerance; ties broken the same way on
/// every run). Throws InputError when a component is infeasible: the message names the
/// variables of the smallest set of equalities found to conflict, through `variableName`
/// (e.g. "the split line in input cell 12 (frozen at 7)"), and `equalityName` names the
/// equalities (e.g. "opposite sides of virtual face 3").
IntervalSolution SolveIntervals(const IntervalProblem& problem,
  const ItemNamer& variableName = {}, const ItemNamer& equalityName = {});

} // namespace ags

#endif
