// SPDX-License-Identifier: GPL-3.0-or-later
#include "IntervalFlow.h"

#include <lemon/list_graph.h>
#include <lemon/network_simplex.h>

#include <cmath>
#include <limits>
#include <unordered_map>

namespace ags
{
namespace
{

/// Costs in units of 2^-24 of the weight: the network simplex cycled on costs in floating
/// point (LEMON warns of it), and integer costs are exact to that resolution.
constexpr double CostScale = 16777216.0;

/// More than any count: the capacity of an unbounded arc.
constexpr long long Unlimited = std::numeric_limits<int>::max();

/// Where a variable appears: up to two (equality, coefficient) pairs.
struct Appearances
{
  std::size_t count = 0;
  std::size_t equality[2] = { 0, 0 };
  long long coefficient[2] = { 0, 0 };
};

} // namespace

FlowResult SolveAsFlow(const std::vector<IntervalVariable>& variables,
  const std::vector<std::size_t>& componentVariables, const std::vector<std::vector<FlowTerm>>& equalities,
  const std::vector<long long>& rhs, std::vector<int>& counts)
{
  std::unordered_map<std::size_t, Appearances> where;
  where.reserve(componentVariables.size());
  for (std::size_t e = 0; e < equalities.size(); ++e)
  {
    for (const FlowTerm& term : equalities[e])
    {
      Appearances& a = where[term.variable];
      if (a.count == 2 || (term.coefficient != 1 && term.coefficient != -1))
      {
        return FlowResult::NotANetwork;
      }
      a.equality[a.count] = e;
      a.coefficient[a.count] = term.coefficient;
      ++a.count;
    }
  }
  // Signs of the equalities, so that every count shared by two has opposite signs there:
  // a two-colouring, breadth first over the equalities a count joins.
  std::vector<std::vector<std::pair<std::size_t, long long>>> joins(equalities.size());
  for (const auto& [variable, a] : where)
  {
    if (a.count == 2)
    {
      // sign[e1] * c1 = -sign[e0] * c0
      const long long relation = -a.coefficient[0] * a.coefficient[1];
      joins[a.equality[0]].emplace_back(a.equality[1], relation);
      joins[a.equality[1]].emplace_back(a.equality[0], relation);
    }
  }
  std::vector<int> sign(equalities.size(), 0);
  std::vector<std::size_t> queue;
  for (std::size_t start = 0; start < equalities.size(); ++start)
  {
    if (sign[start] != 0)
    {
      continue;
    }
    sign[start] = 1;
    queue.assign(1, start);
    for (std::size_t head = 0; head < queue.size(); ++head)
    {
      const std::size_t e = queue[head];
      for (const auto& [other, relation] : joins[e])
      {
        const int wanted = static_cast<int>(sign[e] * relation);
        if (sign[other] == 0)
        {
          sign[other] = wanted;
          queue.push_back(other);
        }
        else if (sign[other] != wanted)
        {
          return FlowResult::NotANetwork;
        }
      }
    }
  }

  // A node per equality and a ground node; equality e, signed, reads inflow − outflow = rhs.
  lemon::ListDigraph graph;
  std::vector<lemon::ListDigraph::Node> node(equalities.size());
  for (auto& n : node)
  {
    n = graph.addNode();
  }
  const lemon::ListDigraph::Node ground = graph.addNode();
  lemon::ListDigraph::NodeMap<long long> supply(graph, 0);
  long long groundSupply = 0;
  for (std::size_t e = 0; e < equalities.size(); ++e)
  {
    supply[node[e]] = -sign[e] * rhs[e]; // LEMON's supply is outflow − inflow
    groundSupply += sign[e] * rhs[e];
  }
  supply[ground] = groundSupply;
  lemon::ListDigraph::ArcMap<long long> lower(graph, 0);
  lemon::ListDigraph::ArcMap<long long> upper(graph, 0);
  lemon::ListDigraph::ArcMap<long long> cost(graph, 0);
  std::vector<std::vector<lemon::ListDigraph::Arc>> arcsOf(componentVariables.size());
  for (std::size_t i = 0; i < componentVariables.size(); ++i)
  {
    const std::size_t v = componentVariables[i];
    const IntervalVariable& variable = variables[v];
    const Appearances& a = where[v];
    // The arc runs from where the signed coefficient is -1 to where it is +1.
    lemon::ListDigraph::Node from = ground;
    lemon::ListDigraph::Node to = ground;
    for (std::size_t k = 0; k < a.count; ++k)
    {
      (sign[a.equality[k]] * a.coefficient[k] > 0 ? to : from) = node[a.equality[k]];
    }
    // w |x - t| on the integers from `lower` to `upper`: falling by w per unit up to
    // floor(t), then w (1 - 2f) to floor(t) + 1, then rising by w.
    const long long low = variable.lower;
    const long long high = variable.upper == std::numeric_limits<int>::max() ? Unlimited : variable.upper;
    const double w = variable.weight;
    const long long below = static_cast<long long>(std::floor(variable.target));
    const double fraction = variable.target - static_cast<double>(below);
    const long long falling = std::min(std::max(low, below), high);
    auto add = [&](long long minimum, long long maximum, double slope) {
      const lemon::ListDigraph::Arc arc = graph.addArc(from, to);
      lower[arc] = minimum;
      upper[arc] = maximum;
      cost[arc] = std::llround(slope * CostScale);
      arcsOf[i].push_back(arc);
    };
    add(low, falling, -w);
    long long risingFrom = falling;
    if (fraction > 0.0 && below >= low && below + 1 <= high)
    {
      add(0, 1, w * (1.0 - 2.0 * fraction));
      risingFrom = below + 1;
    }
    if (high > risingFrom)
    {
      add(0, high == Unlimited ? Unlimited : high - risingFrom, w);
    }
  }
  lemon::NetworkSimplex<lemon::ListDigraph, long long, long long> simplex(graph);
  simplex.lowerMap(lower).upperMap(upper).costMap(cost).supplyMap(supply);
  const auto result = simplex.run();
  if (result == lemon::NetworkSimplex<lemon::ListDigraph, long long, long long>::INFEASIBLE)
  {
    return FlowResult::Infeasible;
  }
  if (result != lemon::NetworkSimplex<lemon::ListDigraph, long long, long long>::OPTIMAL)
  {
    return FlowResult::NotANetwork; // unbounded cannot happen (costs rise); the MILP decides
  }
  for (std::size_t i = 0; i < componentVariables.size(); ++i)
  {
    long long count = 0;
    for (const lemon::ListDigraph::Arc& arc : arcsOf[i])
    {
      count += simplex.flow(arc);
    }
    counts[componentVariables[i]] = static_cast<int>(count);
  }
  return FlowResult::Solved;
}

} // namespace ags
