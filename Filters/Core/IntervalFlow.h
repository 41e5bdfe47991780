// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file IntervalFlow.h
 * @brief The interval assignment of a component that is a network: solved exactly as a
 * minimum-cost flow (LEMON's network simplex) instead of a MILP.
 *
 * In a chain of maps every count sits in at most two equalities (the faces on either side
 * of its edge), with coefficients ±1. When the equalities can be negated so that each
 * count has +1 in one and −1 in the other, each equality is the conservation of flow at a
 * node, each count the flow on an arc between two nodes (or between a node and a ground
 * node, for an edge on the boundary), and the matrix is totally unimodular: the relaxation
 * is integral. The cost w |x − t| is convex and piecewise linear on the integers, so it
 * stays so under the reductions below (ConvexCost.h); each cost becomes parallel arcs of
 * rising cost (in units of 2^-24 of the weights: the optimum is exact for the weights so
 * rounded). Primitives, whose spokes close odd cycles of equalities (a triangle's parity),
 * are no network and stay with the MILP.
 *
 * Before the simplex the network is reduced exactly: a node with one arc fixes its flow,
 * a node with two joins them in series, arcs between the same nodes join in parallel.
 * The maps of a partition hang off the boundary (the ground node) in trees with few
 * cycles, so the reductions leave little or nothing: on the 10^5-vertex skyline the
 * 40,000-node component is solved without a pivot, where the simplex took 0.6-0.9 s.
 */
#ifndef ags_IntervalFlow_h
#define ags_IntervalFlow_h

#include "IntervalAssignment.h"
#include "Progress.h"

#include <cstddef>
#include <vector>

namespace ags
{

struct FlowTerm
{
  std::size_t variable = 0; ///< position in the component's variables
  long long coefficient = 0;
};

enum class FlowResult
{
  NotANetwork, ///< some count has a coefficient other than ±1, three or more equalities, or signs that no negation of rows makes opposite
  Solved,
  Infeasible,
};

/// Solves the component (its variables and its equalities, each with its terms merged)
/// when it is a network, setting `counts` of its variables. `progress` is asked every few
/// thousand steps of the set-up, the reductions, the simplex's set-up and the recovery of
/// the counts whether to go on (throws Aborted when not); the simplex itself is not
/// interrupted.
FlowResult SolveAsFlow(const std::vector<IntervalVariable>& variables,
  const std::vector<std::size_t>& componentVariables, const std::vector<std::vector<FlowTerm>>& equalities,
  const std::vector<long long>& rhs, std::vector<int>& counts, const ProgressCallback& progress = {});

} // namespace ags

#endif
