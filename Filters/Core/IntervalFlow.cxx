// SPDX-License-Identifier: GPL-3.0-or-later
#include "IntervalFlow.h"

#include "ConvexCost.h"
#include "Threads.h"

#include <lemon/list_graph.h>
#include <lemon/network_simplex.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

namespace ags
{
namespace
{

/// Costs in units of 2^-24 of the weight: the network simplex cycled on costs in floating
/// point (LEMON warns of it), and integer costs are exact to that resolution.
constexpr double CostScale = 16777216.0;

/// More than any count: the capacity of an unbounded arc.
constexpr long long Unlimited = std::numeric_limits<int>::max();

/// Steps of the network's set-up and reductions between abort checks (a component of
/// 800,000 counts, a 10^6-vertex skyline's, takes some 0.9 s through them).
constexpr std::size_t StepsPerCheck = 4096;

/// An abort check every StepsPerCheck steps, at the caller's fraction.
void CheckAbortAt(const ProgressCallback& progress, std::size_t step)
{
  if (step % StepsPerCheck == 0)
  {
    ReportProgress(progress, 0.0);
  }
}

/// Where a variable appears: up to two (equality, coefficient) pairs.
struct Appearances
{
  std::size_t count = 0;
  std::size_t equality[2] = { 0, 0 };
  long long coefficient[2] = { 0, 0 };
};

/// The network after reduction: arcs carry convex costs of their flows, each node's flow
/// balance (outflow - inflow) is its supply. Reductions that keep the optimum: a node
/// with one arc fixes its flow; a node with two joins them into one arc (series); arcs
/// between the same two nodes become one (their infimal convolution; parallel); an arc
/// from a node to itself takes its own minimum. On the trees of maps that hang off the
/// boundary (every map's boundary edges run to the ground node) this leaves only the
/// nodes on cycles for the network simplex, whose cost grows faster than linearly with
/// the depth of its spanning tree.
class ReducedNetwork
{
public:
  /// Costs longer than this are left to the simplex, so that reductions stay linear.
  static constexpr std::size_t MostPieces = 256;

  struct Arc
  {
    std::size_t from = 0;
    std::size_t to = 0;
    ConvexCost cost;
    bool alive = true;
  };

  ReducedNetwork(std::vector<long long> supply, std::size_t ground)
    : Supply(std::move(supply))
    , Ground(ground)
    , Incident(Supply.size())
    , Removed(Supply.size(), false)
  {
  }

  void AddArc(std::size_t from, std::size_t to, ConvexCost cost)
  {
    this->Incident[from].push_back(this->Arcs.size());
    this->Incident[to].push_back(this->Arcs.size());
    this->Arcs.push_back({ from, to, std::move(cost), true });
  }

  /// Reduces; false when some node's balance cannot hold. Asks `progress` every few
  /// thousand nodes whether to go on.
  bool Reduce(const ProgressCallback& progress)
  {
    std::size_t visited = 0;
    std::vector<std::size_t> queue;
    for (std::size_t node = 0; node < this->Supply.size(); ++node)
    {
      CheckAbortAt(progress, node);
      if (node != this->Ground)
      {
        for (const std::size_t arc : this->AliveArcs(node))
        {
          if (this->Arcs[arc].alive && !this->MergeParallel(arc))
          {
            return false;
          }
        }
        queue.push_back(node);
      }
    }
    while (!queue.empty())
    {
      CheckAbortAt(progress, ++visited);
      const std::size_t node = queue.back();
      queue.pop_back();
      if (this->Removed[node] || node == this->Ground)
      {
        continue;
      }
      const std::vector<std::size_t> arcs = this->AliveArcs(node);
      if (arcs.size() > 2)
      {
        continue;
      }
      if (arcs.empty())
      {
        if (this->Supply[node] != 0)
        {
          return false;
        }
        this->Removed[node] = true;
        continue;
      }
      if (arcs.size() == 1)
      {
        const long long flow = this->Coefficient(arcs[0], node) * this->Supply[node];
        const Arc& arc = this->Arcs[arcs[0]];
        if (flow < arc.cost.lower || flow > arc.cost.upper)
        {
          return false;
        }
        const std::size_t other = arc.from == node ? arc.to : arc.from;
        this->Supply[other] -= this->Coefficient(arcs[0], other) * flow;
        this->Fix(arcs[0], flow);
        this->Removed[node] = true;
        queue.push_back(other);
        continue;
      }
      if (this->Arcs[arcs[0]].cost.Pieces() + this->Arcs[arcs[1]].cost.Pieces() > MostPieces)
      {
        continue;
      }
      // Series: c_a x_a + c_b x_b = s here, so x_b = c_b (s - c_a x_a); the kept arc a
      // takes b's place at b's far node, which takes this node's supply.
      const std::size_t kept = arcs[0];
      const std::size_t dropped = arcs[1];
      const long long keptCoefficient = this->Coefficient(kept, node);
      const long long droppedCoefficient = this->Coefficient(dropped, node);
      const long long sign = -droppedCoefficient * keptCoefficient;
      const long long offset = droppedCoefficient * this->Supply[node];
      Arc& a = this->Arcs[kept];
      Arc& b = this->Arcs[dropped];
      ConvexCost joined = Sum(a.cost, Substituted(b.cost, sign, offset));
      if (joined.Empty())
      {
        return false;
      }
      a.cost = std::move(joined);
      const std::size_t far = b.from == node ? b.to : b.from;
      (a.from == node ? a.from : a.to) = far;
      this->Supply[far] += this->Supply[node];
      b.alive = false;
      this->Log.push_back({ Step::Series, dropped, kept, sign, offset, {}, {} });
      this->Removed[node] = true;
      this->Incident[far].push_back(kept);
      const std::size_t near = a.from == far ? a.to : a.from;
      if (a.from == a.to)
      {
        // Its flow leaves and enters one node: free, at its own minimum.
        const long long flow = a.cost.ArgMin();
        if (std::llabs(flow) >= ConvexCost::Infinite)
        {
          return false;
        }
        this->Fix(kept, flow);
      }
      else if (!this->MergeParallel(kept))
      {
        return false;
      }
      queue.push_back(far);
      queue.push_back(near);
    }
    return true;
  }

  /// Node `node`'s coefficient of arc `arc`'s flow in its balance.
  long long Coefficient(std::size_t arc, std::size_t node) const
  {
    return this->Arcs[arc].from == node ? 1 : -1;
  }

  const std::vector<Arc>& ArcList() const { return this->Arcs; }
  const std::vector<long long>& Supplies() const { return this->Supply; }
  bool IsRemoved(std::size_t node) const { return this->Removed[node]; }

  /// The flows of the original arcs, given those of the arcs still alive (`flow` per arc,
  /// set for the alive ones): the reductions undone, last first. Asks `progress` every few
  /// thousand steps whether to go on.
  void Recover(std::vector<long long>& flow, const ProgressCallback& progress) const
  {
    flow.resize(this->Arcs.size(), 0);
    std::size_t done = 0;
    for (auto step = this->Log.rbegin(); step != this->Log.rend(); ++step)
    {
      CheckAbortAt(progress, ++done);
      switch (step->kind)
      {
        case Step::Fixed:
          flow[step->arc] = step->value;
          break;
        case Step::Series:
          flow[step->arc] = step->sign * flow[step->other] + step->value;
          break;
        case Step::Parallel:
        {
          const auto [first, second] = SplitOptimally(step->firstCost, step->secondCost, flow[step->merged]);
          flow[step->arc] = first;
          flow[step->other] = step->sign * second;
          break;
        }
      }
    }
  }

private:
  struct Step
  {
    enum Kind
    {
      Fixed,    ///< flow[arc] = value
      Series,   ///< flow[arc] = sign * flow[other] + value
      Parallel, ///< flow[merged] split into flow[arc] and sign * flow[other]
    } kind = Fixed;
    std::size_t arc = 0;
    std::size_t other = 0;
    long long sign = 1;
    long long value = 0;
    ConvexCost firstCost;
    ConvexCost secondCost;
    std::size_t merged = 0;
  };

  std::vector<std::size_t> AliveArcs(std::size_t node)
  {
    std::vector<std::size_t>& incident = this->Incident[node];
    incident.erase(std::remove_if(incident.begin(), incident.end(),
                     [&](std::size_t arc) {
                       const Arc& a = this->Arcs[arc];
                       return !a.alive || (a.from != node && a.to != node);
                     }),
      incident.end());
    std::sort(incident.begin(), incident.end());
    incident.erase(std::unique(incident.begin(), incident.end()), incident.end());
    return incident;
  }

  void Fix(std::size_t arc, long long flow)
  {
    this->Arcs[arc].alive = false;
    this->Log.push_back({ Step::Fixed, arc, 0, 1, flow, {}, {} });
  }

  /// Joins arc `arc` with the arcs that run between the same two nodes, looked up at the
  /// end with fewer arcs (the ground node has thousands). False when the joined cost is
  /// empty.
  bool MergeParallel(std::size_t arc)
  {
    for (bool merging = true; merging;)
    {
      merging = false;
      const std::size_t from = this->Arcs[arc].from;
      const std::size_t to = this->Arcs[arc].to;
      const std::size_t node = this->Incident[from].size() <= this->Incident[to].size() ? from : to;
      for (const std::size_t other : this->AliveArcs(node))
      {
        const Arc& a = this->Arcs[arc];
        const Arc& c = this->Arcs[other];
        const bool same = c.from == a.from && c.to == a.to;
        if (other == arc || !(same || (c.from == a.to && c.to == a.from)) ||
          a.cost.Pieces() + c.cost.Pieces() > MostPieces)
        {
          continue;
        }
        // x_merged = x_arc + x_other, or x_arc - x_other against it: the second cost as
        // one of -x_other.
        ConvexCost second = same ? c.cost : Substituted(c.cost, -1, 0);
        ConvexCost merged = InfimalConvolution(a.cost, second);
        if (merged.Empty())
        {
          return false;
        }
        const std::size_t id = this->Arcs.size();
        Step step{ Step::Parallel, arc, other, same ? 1 : -1, 0, a.cost, std::move(second) };
        step.merged = id;
        this->Log.push_back(std::move(step));
        this->Arcs[arc].alive = false;
        this->Arcs[other].alive = false;
        this->AddArc(from, to, std::move(merged));
        arc = id;
        merging = true;
        break;
      }
    }
    return true;
  }

  std::vector<long long> Supply;
  std::size_t Ground;
  std::vector<std::vector<std::size_t>> Incident;
  std::vector<bool> Removed;
  std::vector<Arc> Arcs;
  std::vector<Step> Log;
};

/// The cost w |x - t| of a count, on the integers of its bounds.
ConvexCost CountCost(const IntervalVariable& variable)
{
  const long long weight = std::llround(variable.weight * CostScale);
  const long long below = static_cast<long long>(std::floor(variable.target));
  const double fraction = variable.target - static_cast<double>(below);
  ConvexCost cost;
  if (fraction > 0.0)
  {
    // Between floor(t) and floor(t) + 1 it changes by w (1 - 2f).
    cost.breaks = { below, below + 1 };
    cost.slopes = { -weight, std::llround(variable.weight * (1.0 - 2.0 * fraction) * CostScale), weight };
  }
  else
  {
    cost.breaks = { below };
    cost.slopes = { -weight, weight };
  }
  ConvexCost bounds;
  bounds.lower = variable.lower;
  bounds.upper = variable.upper == std::numeric_limits<int>::max() ? ConvexCost::Infinite : variable.upper;
  return Sum(cost, bounds);
}

/// Adds the arcs of a cost to the simplex's graph, recording each with the direction it
/// counts in: one arc per piece, the first carrying the lower bound; flows at and above
/// zero forward from `from` to `to`, flows below zero as a flow back (convexity keeps the
/// two from running at once to any gain).
void AddCostArcs(lemon::ListDigraph& graph, lemon::ListDigraph::Node from, lemon::ListDigraph::Node to,
  const ConvexCost& cost, lemon::ListDigraph::ArcMap<long long>& lower,
  lemon::ListDigraph::ArcMap<long long>& upper, lemon::ListDigraph::ArcMap<long long>& unitCost,
  std::vector<std::pair<lemon::ListDigraph::Arc, long long>>& arcs)
{
  auto addPart = [&](const ConvexCost& part, bool forward) {
    for (std::size_t i = 0; i < part.Pieces(); ++i)
    {
      const long long start = part.PieceStart(i);
      const long long end = part.PieceEnd(i);
      const lemon::ListDigraph::Arc arc = forward ? graph.addArc(from, to) : graph.addArc(to, from);
      lower[arc] = i == 0 ? start : 0;
      upper[arc] = end >= ConvexCost::Infinite ? Unlimited : i == 0 ? end : end - start;
      unitCost[arc] = part.slopes[i];
      arcs.emplace_back(arc, forward ? 1 : -1);
    }
  };
  ConvexCost nonNegative;
  nonNegative.lower = 0;
  if (cost.upper > 0)
  {
    addPart(cost.lower < 0 ? Sum(cost, nonNegative) : cost, true);
  }
  if (cost.lower < 0)
  {
    addPart(Sum(Substituted(cost, -1, 0), nonNegative), false);
  }
}

/// What the reductions left, by the network simplex: the flows of the arcs still alive.
/// Asks `progress` whether to go on while it sets the simplex up and reads its flows; the
/// simplex itself is not interrupted (the reductions leave nothing of a 10^6-vertex
/// skyline's component, so it does not run there).
FlowResult SolveRemainder(const ReducedNetwork& network, std::vector<long long>& flow, const ProgressCallback& progress)
{
  const std::vector<ReducedNetwork::Arc>& arcs = network.ArcList();
  const std::vector<long long>& supplies = network.Supplies();
  // A node neither removed nor on an arc (the ground node, say) must be balanced.
  auto balanced = [&](const std::vector<bool>& placed) {
    for (std::size_t n = 0; n < supplies.size(); ++n)
    {
      if (!network.IsRemoved(n) && !placed[n] && supplies[n] != 0)
      {
        return false;
      }
    }
    return true;
  };
  if (std::none_of(arcs.begin(), arcs.end(), [](const ReducedNetwork::Arc& arc) { return arc.alive; }))
  {
    return balanced(std::vector<bool>(supplies.size(), false)) ? FlowResult::Solved : FlowResult::Infeasible;
  }
  lemon::ListDigraph graph;
  std::vector<lemon::ListDigraph::Node> node(supplies.size(), lemon::INVALID);
  lemon::ListDigraph::NodeMap<long long> nodeSupply(graph, 0);
  lemon::ListDigraph::ArcMap<long long> lower(graph, 0);
  lemon::ListDigraph::ArcMap<long long> upper(graph, 0);
  lemon::ListDigraph::ArcMap<long long> cost(graph, 0);
  auto nodeOf = [&](std::size_t n) {
    if (node[n] == lemon::INVALID)
    {
      node[n] = graph.addNode();
      nodeSupply[node[n]] = supplies[n];
    }
    return node[n];
  };
  std::vector<std::vector<std::pair<lemon::ListDigraph::Arc, long long>>> simplexArcs(arcs.size());
  for (std::size_t a = 0; a < arcs.size(); ++a)
  {
    CheckAbortAt(progress, a);
    if (arcs[a].alive)
    {
      AddCostArcs(graph, nodeOf(arcs[a].from), nodeOf(arcs[a].to), arcs[a].cost, lower, upper, cost, simplexArcs[a]);
    }
  }
  std::vector<bool> placed(supplies.size());
  for (std::size_t n = 0; n < supplies.size(); ++n)
  {
    placed[n] = node[n] != lemon::INVALID;
  }
  if (!balanced(placed))
  {
    return FlowResult::Infeasible;
  }
  lemon::NetworkSimplex<lemon::ListDigraph, long long, long long> simplex(graph);
  simplex.lowerMap(lower).upperMap(upper).costMap(cost).supplyMap(nodeSupply);
  const auto result = simplex.run();
  if (result == lemon::NetworkSimplex<lemon::ListDigraph, long long, long long>::INFEASIBLE)
  {
    return FlowResult::Infeasible;
  }
  if (result != lemon::NetworkSimplex<lemon::ListDigraph, long long, long long>::OPTIMAL)
  {
    return FlowResult::NotANetwork; // unbounded cannot happen (costs rise); the MILP decides
  }
  for (std::size_t a = 0; a < arcs.size(); ++a)
  {
    CheckAbortAt(progress, a);
    for (const auto& [arc, direction] : simplexArcs[a])
    {
      flow[a] += direction * simplex.flow(arc);
    }
  }
  return FlowResult::Solved;
}

} // namespace

FlowResult SolveAsFlow(const std::vector<IntervalVariable>& variables,
  const std::vector<std::size_t>& componentVariables, const std::vector<std::vector<FlowTerm>>& equalities,
  const std::vector<long long>& rhs, std::vector<int>& counts, const ProgressCallback& progress)
{
  std::vector<Appearances> where(componentVariables.size());
  for (std::size_t e = 0; e < equalities.size(); ++e)
  {
    CheckAbortAt(progress, e);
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
  const DestroyedApartOnThrow<std::vector<std::vector<std::pair<std::size_t, long long>>>> joinsOnAbort(joins);
  for (const Appearances& a : where)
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
    CheckAbortAt(progress, start);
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

  // A node per equality and a ground node; equality e, signed, reads inflow − outflow =
  // rhs, i.e. a supply (outflow − inflow) of −rhs. An arc per count runs from where its
  // signed coefficient is −1 to where it is +1 (the ground node for a second appearance
  // it lacks).
  const std::size_t ground = equalities.size();
  std::vector<long long> supply(equalities.size() + 1, 0);
  for (std::size_t e = 0; e < equalities.size(); ++e)
  {
    supply[e] = -sign[e] * rhs[e];
    supply[ground] += sign[e] * rhs[e];
  }
  ReducedNetwork network(std::move(supply), ground);
  const DestroyedApartOnThrow<ReducedNetwork> networkOnAbort(network);
  for (std::size_t i = 0; i < componentVariables.size(); ++i)
  {
    CheckAbortAt(progress, i);
    const Appearances& a = where[i];
    std::size_t from = ground;
    std::size_t to = ground;
    for (std::size_t k = 0; k < a.count; ++k)
    {
      (sign[a.equality[k]] * a.coefficient[k] > 0 ? to : from) = a.equality[k];
    }
    network.AddArc(from, to, CountCost(variables[componentVariables[i]]));
  }
  if (!network.Reduce(progress))
  {
    return FlowResult::Infeasible;
  }

  std::vector<long long> flow(network.ArcList().size(), 0);
  const FlowResult remainder = SolveRemainder(network, flow, progress);
  if (remainder != FlowResult::Solved)
  {
    return remainder;
  }
  network.Recover(flow, progress);
  for (std::size_t i = 0; i < componentVariables.size(); ++i)
  {
    CheckAbortAt(progress, i);
    const IntervalVariable& variable = variables[componentVariables[i]];
    if (flow[i] < variable.lower || flow[i] > variable.upper)
    {
      throw std::logic_error("the interval network's reduction gave a count out of its bounds");
    }
    counts[componentVariables[i]] = static_cast<int>(flow[i]);
  }
  return FlowResult::Solved;
}

} // namespace ags
