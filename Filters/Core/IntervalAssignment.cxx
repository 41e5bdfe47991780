// SPDX-License-Identifier: GPL-3.0-or-later
#include "IntervalAssignment.h"

#include "DisjointSets.h"
#include "IntervalFlow.h"
#include "Threads.h"

#include <glpk.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <memory>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace ags
{
namespace
{

constexpr std::size_t NoIndex = std::numeric_limits<std::size_t>::max();
constexpr int Unbounded = std::numeric_limits<int>::max();
constexpr double Infinity = std::numeric_limits<double>::infinity();

/// Names one message lists of each kind before "and N more".
constexpr std::size_t NamesPerMessage = 10;

/// The small-component search takes at most this many variables and coefficients of at
/// most this size (its 64-bit sums then cannot overflow), and gives a component to GLPK
/// after trying this many values: about what one GLPK solve costs.
constexpr std::size_t SearchMaximumVariables = 16;
constexpr long long SearchMaximumCoefficient = 1 << 20;
constexpr std::size_t SearchNodeBudget = 2000;

/// Branch and bound stops after this many calls of its callback (a few per subproblem): the
/// last resort where counts stay unbounded (BoundNearRelaxation found its bound too wide).
/// On equalities with a fractional solution but no integer one, GLPK's root preprocessing
/// would raise the bounds by rounding, one step per call, for ever, the tree never growing
/// past its root.
constexpr long MilpStepLimit = 100000;

/// The proximity bound is used up to this reach (in counts either side of the relaxation).
constexpr double ProximityReachLimit = 1e6;

/// A GLPK value closer than this (relative to its size, at least 1) to an integer is that
/// integer. glp_intopt rounds its integer columns itself; the simplex's are checked so.
constexpr double IntegralityTolerance = 1e-9;

/// Equalities or counts between abort checks in the passes over a whole problem or component
/// (a 10^6-vertex skyline's 900,000 equalities take some 0.1 s a pass).
constexpr std::size_t ItemsPerAbortCheck = 4096;

/// Wide enough for any sum of int coefficient times int count over many terms.
__extension__ typedef __int128 WideInteger;

std::string Quote(double value)
{
  std::ostringstream s;
  s << value;
  return s.str();
}

/// [first, last) of a flat index array.
struct IndexRange
{
  const std::size_t* first;
  const std::size_t* last;
  const std::size_t* begin() const { return first; }
  const std::size_t* end() const { return last; }
  std::size_t size() const { return static_cast<std::size_t>(last - first); }
  std::size_t operator[](std::size_t i) const { return first[i]; }
};

/// The equalities with each variable at most once, repeated terms summed and zero
/// coefficients dropped (GLPK aborts on a row that names a column twice), stored flat.
struct Equalities
{
  std::vector<std::size_t> start{ 0 }; ///< equality e's terms are [start[e], start[e + 1])
  std::vector<std::size_t> variable;
  std::vector<long long> coefficient;
  std::vector<long long> rhs;

  std::size_t Size() const { return rhs.size(); }
  std::size_t TermCount(std::size_t e) const { return start[e + 1] - start[e]; }
};

/// The variables and equalities of each component, flat, components numbered by their
/// smallest variable and each list ascending, so that the output does not depend on the
/// order the union-find met the terms in.
struct Components
{
  std::vector<std::size_t> variableStart{ 0 };
  std::vector<std::size_t> variables;
  std::vector<std::size_t> equalityStart{ 0 };
  std::vector<std::size_t> equalities;

  std::size_t Size() const { return variableStart.size() - 1; }
  IndexRange Variables(std::size_t c) const
  {
    return { variables.data() + variableStart[c], variables.data() + variableStart[c + 1] };
  }
  IndexRange EqualitiesOf(std::size_t c) const
  {
    return { equalities.data() + equalityStart[c], equalities.data() + equalityStart[c + 1] };
  }
};

/// "a, b and c", or the first NamesPerMessage names and "and N more".
std::string NameList(IndexRange items, const ItemNamer& namer, const std::string& kind)
{
  const std::size_t shown = std::min(items.size(), NamesPerMessage);
  std::string text;
  for (std::size_t i = 0; i < shown; ++i)
  {
    if (i > 0)
    {
      text += i + 1 == shown && shown == items.size() ? " and " : ", ";
    }
    text += NameOf(namer, kind, items[i]);
  }
  if (items.size() > shown)
  {
    text += " and " + std::to_string(items.size() - shown) + " more";
  }
  return text;
}

[[noreturn]] void ThrowInfeasible(IndexRange variables, IndexRange equalities,
  const ItemNamer& variableName, const ItemNamer& equalityName)
{
  throw InputError("no integer counts within the bounds of " +
    NameList(variables, variableName, "variable") + " satisfy " +
    NameList(equalities, equalityName, "equality"));
}

void ValidateVariables(const IntervalProblem& problem, const ItemNamer& variableName)
{
  for (std::size_t v = 0; v < problem.variables.size(); ++v)
  {
    const IntervalVariable& variable = problem.variables[v];
    if (!std::isfinite(variable.target))
    {
      throw InputError(NameOf(variableName, "variable", v) + " has a non-finite target " +
        Quote(variable.target));
    }
    if (!(std::isfinite(variable.weight) && variable.weight >= 0.0))
    {
      throw InputError(NameOf(variableName, "variable", v) + " has weight " +
        Quote(variable.weight) + ": a weight must be finite and not negative");
    }
    if (variable.lower > variable.upper)
    {
      throw InputError(NameOf(variableName, "variable", v) + " has its lower bound " +
        std::to_string(variable.lower) + " above its upper bound " +
        std::to_string(variable.upper));
    }
  }
}

Equalities NormalizeEqualities(
  const IntervalProblem& problem, const ItemNamer& equalityName, const ProgressCallback& progress)
{
  const std::size_t variableCount = problem.variables.size();
  Equalities normalized;
  std::vector<std::pair<std::size_t, long long>> terms;
  const LoopProgress checks(progress, problem.equalities.size(), 0.0, 0.0, ItemsPerAbortCheck);
  for (std::size_t e = 0; e < problem.equalities.size(); ++e)
  {
    checks(e);
    const IntervalEquality& equality = problem.equalities[e];
    terms.clear();
    for (const IntervalTerm& term : equality.terms)
    {
      if (term.variable >= variableCount)
      {
        throw InputError(NameOf(equalityName, "equality", e) + " names variable " +
          std::to_string(term.variable) + ", but there are only " +
          std::to_string(variableCount) + " variables");
      }
      terms.emplace_back(term.variable, term.coefficient);
    }
    std::sort(terms.begin(), terms.end());
    for (std::size_t t = 0; t < terms.size();)
    {
      const std::size_t variable = terms[t].first;
      long long coefficient = 0;
      for (; t < terms.size() && terms[t].first == variable; ++t)
      {
        coefficient += terms[t].second;
      }
      if (coefficient != 0)
      {
        normalized.variable.push_back(variable);
        normalized.coefficient.push_back(coefficient);
      }
    }
    if (normalized.variable.size() == normalized.start.back() && equality.rhs != 0)
    {
      throw InputError(NameOf(equalityName, "equality", e) + " cannot hold: its terms cancel, " +
        "leaving 0 = " + std::to_string(equality.rhs));
    }
    normalized.start.push_back(normalized.variable.size());
    normalized.rhs.push_back(equality.rhs);
  }
  return normalized;
}

Components FindComponents(std::size_t variableCount, const Equalities& equalities, const ProgressCallback& progress)
{
  DisjointSets sets(variableCount);
  const LoopProgress joinChecks(progress, equalities.Size(), 0.0, 0.0, ItemsPerAbortCheck);
  for (std::size_t e = 0; e < equalities.Size(); ++e)
  {
    joinChecks(e);
    for (std::size_t t = equalities.start[e] + 1; t < equalities.start[e + 1]; ++t)
    {
      sets.Join(equalities.variable[equalities.start[e]], equalities.variable[t]);
    }
  }
  // Counting sort into the flat lists, components in order of their smallest variable.
  std::vector<std::size_t> componentOfRoot(variableCount, NoIndex);
  std::vector<std::size_t> componentOf(variableCount);
  std::vector<std::size_t> variableCounts;
  const LoopProgress variableChecks(progress, variableCount, 0.0, 0.0, ItemsPerAbortCheck);
  for (std::size_t v = 0; v < variableCount; ++v)
  {
    variableChecks(v);
    std::size_t& component = componentOfRoot[sets.Find(v)];
    if (component == NoIndex)
    {
      component = variableCounts.size();
      variableCounts.push_back(0);
    }
    componentOf[v] = component;
    ++variableCounts[component];
  }
  const std::size_t componentCount = variableCounts.size();
  std::vector<std::size_t> equalityCounts(componentCount, 0);
  for (std::size_t e = 0; e < equalities.Size(); ++e)
  {
    if (equalities.TermCount(e) > 0)
    {
      ++equalityCounts[componentOf[equalities.variable[equalities.start[e]]]];
    }
  }

  Components components;
  components.variableStart.resize(componentCount + 1);
  components.equalityStart.resize(componentCount + 1);
  for (std::size_t c = 0; c < componentCount; ++c)
  {
    components.variableStart[c + 1] = components.variableStart[c] + variableCounts[c];
    components.equalityStart[c + 1] = components.equalityStart[c] + equalityCounts[c];
  }
  components.variables.resize(variableCount);
  components.equalities.resize(components.equalityStart.back());
  std::vector<std::size_t> next(
    components.variableStart.begin(), components.variableStart.end() - 1);
  for (std::size_t v = 0; v < variableCount; ++v)
  {
    components.variables[next[componentOf[v]]++] = v;
  }
  next.assign(components.equalityStart.begin(), components.equalityStart.end() - 1);
  for (std::size_t e = 0; e < equalities.Size(); ++e)
  {
    if (equalities.TermCount(e) > 0)
    {
      components.equalities[next[componentOf[equalities.variable[equalities.start[e]]]]++] = e;
    }
  }
  return components;
}

/// The integer in [lower, upper] nearest `target`, halves rounded up.
int NearestCount(double target, int lower, int upper)
{
  if (target <= lower)
  {
    return lower;
  }
  if (target >= upper)
  {
    return upper;
  }
  // target - floor(target) is exact, where floor(target + 0.5) rounds 0.49999999999999994 up.
  const double below = std::floor(target);
  return static_cast<int>(target - below >= 0.5 ? below + 1.0 : below);
}

/// True when every equality says x_a = x_b (c x_a - c x_b = 0): the component's variables,
/// connected by them, are all equal.
bool IsEqualChain(const Equalities& equalities, IndexRange componentEqualities)
{
  for (const std::size_t e : componentEqualities)
  {
    const std::size_t first = equalities.start[e];
    if (equalities.TermCount(e) != 2 || equalities.rhs[e] != 0 ||
      equalities.coefficient[first] != -equalities.coefficient[first + 1])
    {
      return false;
    }
  }
  return true;
}

enum class SearchResult
{
  Solved,
  Infeasible,
  Undecided ///< the budget ran out: GLPK decides
};

/// Exhaustive branch and bound for small components. Variables are taken in a fixed order;
/// one that is the last unknown of an equality follows from it, the others are branched on
/// with their values in order of distance from the target (so that their cost grows), and a
/// branch stops where its cost plus the least the remaining variables can cost reaches the
/// best found. Exhausting the tree proves the optimum, or that there is none.
class SmallComponentSearch
{
public:
  SearchResult Run(const IntervalProblem& problem, const Equalities& equalities,
    IndexRange variables, IndexRange componentEqualities,
    const std::vector<std::size_t>& localIndex, std::vector<int>& counts)
  {
    if (!this->Plan(problem, equalities, variables, componentEqualities, localIndex))
    {
      return SearchResult::Undecided;
    }
    this->BestCost = Infinity;
    this->Nodes = 0;
    if (!this->Descend(0, 0.0))
    {
      return SearchResult::Undecided;
    }
    if (this->BestCost == Infinity)
    {
      return SearchResult::Infeasible;
    }
    for (std::size_t i = 0; i < variables.size(); ++i)
    {
      counts[variables[i]] = static_cast<int>(this->BestValue[i]);
    }
    return SearchResult::Solved;
  }

private:
  struct EqualityBound
  {
    std::size_t equality;    ///< local
    double unknownTargetSum; ///< sum c_i t_i over its unknowns
    double cheapestShift;    ///< the least w_i / |c_i| over them
    double unknownLeastCost; ///< the sum of their LeastCost
  };

  struct Step
  {
    std::size_t variable;         ///< local index
    std::size_t forcingEquality;  ///< the equality it follows from, or NoIndex: branched on
    long long forcingCoefficient; ///< its coefficient there
    std::size_t checkBegin;       ///< [checkBegin, checkEnd) of Checks: the equalities
    std::size_t checkEnd;         ///< whose last unknown it is, beside the forcing one
  };

  /// Orders the variables and finds what each step forces and checks; false when the
  /// component does not suit the search.
  bool Plan(const IntervalProblem& problem, const Equalities& equalities, IndexRange variables,
    IndexRange componentEqualities, const std::vector<std::size_t>& localIndex)
  {
    const std::size_t variableCount = variables.size();
    if (variableCount > SearchMaximumVariables)
    {
      return false;
    }
    this->Target.resize(variableCount);
    this->Weight.resize(variableCount);
    this->Lower.resize(variableCount);
    this->Upper.resize(variableCount);
    for (std::size_t i = 0; i < variableCount; ++i)
    {
      const IntervalVariable& variable = problem.variables[variables[i]];
      this->Target[i] = variable.target;
      this->Weight[i] = variable.weight;
      this->Lower[i] = variable.lower;
      this->Upper[i] = variable.upper;
    }

    // Each variable's occurrences (local equality, coefficient), flat.
    const std::size_t equalityCount = componentEqualities.size();
    this->OccurrenceStart.assign(variableCount + 1, 0);
    for (const std::size_t e : componentEqualities)
    {
      for (std::size_t t = equalities.start[e]; t < equalities.start[e + 1]; ++t)
      {
        if (std::abs(equalities.coefficient[t]) > SearchMaximumCoefficient)
        {
          return false;
        }
        ++this->OccurrenceStart[localIndex[equalities.variable[t]] + 1];
      }
    }
    std::partial_sum(this->OccurrenceStart.begin(), this->OccurrenceStart.end(),
      this->OccurrenceStart.begin());
    this->OccurrenceEquality.resize(this->OccurrenceStart.back());
    this->OccurrenceCoefficient.resize(this->OccurrenceStart.back());
    this->Rhs.resize(equalityCount);
    this->Sum.assign(equalityCount, 0);
    this->Unknowns.resize(equalityCount);
    std::vector<std::size_t>& next = this->NextSlot;
    next.assign(this->OccurrenceStart.begin(), this->OccurrenceStart.end() - 1);
    for (std::size_t j = 0; j < equalityCount; ++j)
    {
      const std::size_t e = componentEqualities[j];
      this->Rhs[j] = equalities.rhs[e];
      this->Unknowns[j] = equalities.TermCount(e);
      for (std::size_t t = equalities.start[e]; t < equalities.start[e + 1]; ++t)
      {
        const std::size_t slot = next[localIndex[equalities.variable[t]]]++;
        this->OccurrenceEquality[slot] = j;
        this->OccurrenceCoefficient[slot] = equalities.coefficient[t];
      }
    }

    // Take a forced variable whenever there is one, else branch on the weighted variable in
    // the most equalities: it leaves the fewest unknowns.
    this->Steps.clear();
    this->Checks.clear();
    this->Assigned.assign(variableCount, false);
    std::vector<std::size_t>& forcing = this->Forcing;
    forcing.clear();
    for (std::size_t j = 0; j < equalityCount; ++j)
    {
      if (this->Unknowns[j] == 1)
      {
        forcing.push_back(j);
      }
    }
    while (this->Steps.size() < variableCount)
    {
      Step step{ NoIndex, NoIndex, 0, 0, 0 };
      while (!forcing.empty() && step.variable == NoIndex)
      {
        const std::size_t j = forcing.back();
        forcing.pop_back();
        if (this->Unknowns[j] != 1)
        {
          continue; // its last unknown was forced by another equality meanwhile
        }
        const std::size_t e = componentEqualities[j];
        for (std::size_t t = equalities.start[e]; t < equalities.start[e + 1]; ++t)
        {
          const std::size_t i = localIndex[equalities.variable[t]];
          if (!this->Assigned[i])
          {
            step.variable = i;
            step.forcingEquality = j;
            step.forcingCoefficient = equalities.coefficient[t];
          }
        }
      }
      if (step.variable == NoIndex)
      {
        step.variable = this->BranchVariable();
        if (this->Weight[step.variable] == 0.0 && this->Upper[step.variable] == Unbounded)
        {
          return false; // a free variable of no cost: no bound would ever stop its values
        }
      }
      const std::size_t i = step.variable;
      this->Assigned[i] = true;
      step.checkBegin = this->Checks.size();
      for (std::size_t o = this->OccurrenceStart[i]; o < this->OccurrenceStart[i + 1]; ++o)
      {
        const std::size_t j = this->OccurrenceEquality[o];
        if (--this->Unknowns[j] == 1)
        {
          forcing.push_back(j);
        }
        else if (this->Unknowns[j] == 0 && j != step.forcingEquality)
        {
          this->Checks.push_back(j);
        }
      }
      step.checkEnd = this->Checks.size();
      this->Steps.push_back(step);
    }

    this->LeastCost.resize(variableCount);
    for (std::size_t i = 0; i < variableCount; ++i)
    {
      this->LeastCost[i] =
        this->Cost(i, NearestCount(this->Target[i], this->Lower[i], this->Upper[i]));
    }
    this->LeastCostFrom.assign(variableCount + 1, 0.0);
    for (std::size_t s = variableCount; s-- > 0;)
    {
      this->LeastCostFrom[s] =
        this->LeastCostFrom[s + 1] + this->LeastCost[this->Steps[s].variable];
    }

    // The equalities that still have weighted unknowns after each step, for their bound.
    this->Assigned.assign(variableCount, false);
    this->EqualityBoundStart.assign(variableCount + 1, 0);
    this->EqualityBounds.clear();
    for (std::size_t s = 0; s < variableCount; ++s)
    {
      this->Assigned[this->Steps[s].variable] = true;
      for (std::size_t j = 0; j < equalityCount; ++j)
      {
        EqualityBound bound{ j, 0.0, Infinity, 0.0 };
        const std::size_t e = componentEqualities[j];
        for (std::size_t t = equalities.start[e]; t < equalities.start[e + 1]; ++t)
        {
          const std::size_t i = localIndex[equalities.variable[t]];
          if (!this->Assigned[i])
          {
            const double coefficient = static_cast<double>(equalities.coefficient[t]);
            bound.unknownTargetSum += coefficient * this->Target[i];
            bound.cheapestShift =
              std::min(bound.cheapestShift, this->Weight[i] / std::abs(coefficient));
            bound.unknownLeastCost += this->LeastCost[i];
          }
        }
        if (bound.cheapestShift > 0.0 && bound.cheapestShift < Infinity)
        {
          this->EqualityBounds.push_back(bound);
        }
      }
      this->EqualityBoundStart[s + 1] = this->EqualityBounds.size();
    }
    this->Value.assign(variableCount, 0);
    this->BestValue.assign(variableCount, 0);
    return true;
  }

  std::size_t BranchVariable() const
  {
    std::size_t best = NoIndex;
    auto occurrences = [this](std::size_t i) {
      return this->OccurrenceStart[i + 1] - this->OccurrenceStart[i];
    };
    for (std::size_t i = 0; i < this->Assigned.size(); ++i)
    {
      if (this->Assigned[i])
      {
        continue;
      }
      if (best == NoIndex || (this->Weight[i] > 0.0) > (this->Weight[best] > 0.0) ||
        ((this->Weight[i] > 0.0) == (this->Weight[best] > 0.0) &&
          occurrences(i) > occurrences(best)))
      {
        best = i;
      }
    }
    return best;
  }

  double Cost(std::size_t i, long long value) const
  {
    return this->Weight[i] * std::abs(static_cast<double>(value) - this->Target[i]);
  }

  /// False when the budget ran out.
  bool Descend(std::size_t s, double cost)
  {
    if (s == this->Steps.size())
    {
      if (cost < this->BestCost)
      {
        this->BestCost = cost;
        this->BestValue = this->Value;
      }
      return true;
    }
    const Step& step = this->Steps[s];
    const std::size_t i = step.variable;
    const double rest = this->LeastCostFrom[s + 1];
    if (step.forcingEquality != NoIndex)
    {
      const std::size_t j = step.forcingEquality;
      const long long remainder = this->Rhs[j] - this->Sum[j];
      if (remainder % step.forcingCoefficient != 0)
      {
        return true;
      }
      const long long value = remainder / step.forcingCoefficient;
      if (value < this->Lower[i] || value > this->Upper[i])
      {
        return true;
      }
      const double newCost = cost + this->Cost(i, value);
      return newCost + rest >= this->BestCost || this->Try(s, value, newCost);
    }
    long long value = NearestCount(this->Target[i], this->Lower[i], this->Upper[i]);
    long long below = value - 1;
    long long above = value + 1;
    while (true)
    {
      const double newCost = cost + this->Cost(i, value);
      if (newCost + rest >= this->BestCost)
      {
        return true; // the values after it cost no less
      }
      if (!this->Try(s, value, newCost))
      {
        return false;
      }
      const bool belowInBounds = below >= this->Lower[i];
      const bool aboveInBounds = above <= this->Upper[i];
      if (!belowInBounds && !aboveInBounds)
      {
        return true;
      }
      const double target = this->Target[i];
      const bool aboveNearer = static_cast<double>(above) - target <=
        target - static_cast<double>(below); // ties up, as NearestCount
      value = aboveInBounds && (!belowInBounds || aboveNearer) ? above++ : below--;
    }
  }

  /// Beyond LeastCostFrom[s + 1]: what the unknowns of one equality must cost more than
  /// their least to satisfy it. Relaxed to real counts without bounds, sum c_i x_i = r costs
  /// at least |r - sum c_i t_i| times the least w_i / |c_i| of its unknowns.
  double EqualityBoundAfter(std::size_t s) const
  {
    double excess = 0.0;
    for (std::size_t b = this->EqualityBoundStart[s]; b < this->EqualityBoundStart[s + 1]; ++b)
    {
      const EqualityBound& bound = this->EqualityBounds[b];
      const std::size_t j = bound.equality;
      const double remainder = static_cast<double>(this->Rhs[j] - this->Sum[j]);
      const double leastShiftCost =
        std::abs(remainder - bound.unknownTargetSum) * bound.cheapestShift;
      excess = std::max(excess, leastShiftCost - bound.unknownLeastCost);
    }
    return excess;
  }

  /// Sets step s's variable to `value`, checks the equalities it completes and goes on.
  bool Try(std::size_t s, long long value, double cost)
  {
    if (++this->Nodes > SearchNodeBudget)
    {
      return false;
    }
    const Step& step = this->Steps[s];
    const std::size_t i = step.variable;
    this->Value[i] = value;
    for (std::size_t o = this->OccurrenceStart[i]; o < this->OccurrenceStart[i + 1]; ++o)
    {
      this->Sum[this->OccurrenceEquality[o]] += this->OccurrenceCoefficient[o] * value;
    }
    bool holds = true;
    for (std::size_t c = step.checkBegin; c < step.checkEnd && holds; ++c)
    {
      holds = this->Sum[this->Checks[c]] == this->Rhs[this->Checks[c]];
    }
    const bool withinBudget = !holds ||
      cost + this->LeastCostFrom[s + 1] + this->EqualityBoundAfter(s) >= this->BestCost ||
      this->Descend(s + 1, cost);
    for (std::size_t o = this->OccurrenceStart[i]; o < this->OccurrenceStart[i + 1]; ++o)
    {
      this->Sum[this->OccurrenceEquality[o]] -= this->OccurrenceCoefficient[o] * value;
    }
    return withinBudget;
  }

  // Kept between components so that their buffers are allocated once.
  std::vector<double> Target, Weight;
  std::vector<int> Lower, Upper;
  std::vector<std::size_t> OccurrenceStart, OccurrenceEquality;
  std::vector<long long> OccurrenceCoefficient;
  std::vector<long long> Rhs, Sum;
  std::vector<std::size_t> Unknowns;
  std::vector<bool> Assigned;
  std::vector<Step> Steps;
  std::vector<std::size_t> Checks;
  std::vector<std::size_t> NextSlot, Forcing;
  std::vector<double> LeastCost;     ///< a variable's cost at its nearest count
  std::vector<double> LeastCostFrom; ///< the sum of LeastCost over the steps from s on
  std::vector<std::size_t> EqualityBoundStart; ///< step s's are [start[s], start[s + 1])
  std::vector<EqualityBound> EqualityBounds;
  std::vector<long long> Value, BestValue;
  double BestCost = Infinity;
  std::size_t Nodes = 0;
};

/// glp_intopt's callback, `steps` a long: a deterministic limit, where tm_lim would depend
/// on the machine.
void StopAtStepLimit(glp_tree* tree, void* steps)
{
  if (++*static_cast<long*>(steps) > MilpStepLimit)
  {
    glp_ios_terminate(tree);
  }
}

/// False when an equality's coefficients have a common divisor that its right-hand side
/// lacks (2 x - 2 y = 1): no integers satisfy it, whatever the bounds.
bool DivisibilityHolds(const Equalities& equalities, IndexRange componentEqualities)
{
  for (const std::size_t e : componentEqualities)
  {
    long long divisor = 0;
    for (std::size_t t = equalities.start[e]; t < equalities.start[e + 1]; ++t)
    {
      divisor = std::gcd(divisor, equalities.coefficient[t]);
    }
    if (equalities.rhs[e] % divisor != 0)
    {
      return false;
    }
  }
  return true;
}

struct GlpkProblemDeleter
{
  void operator()(glp_prob* problem) const { glp_delete_prob(problem); }
};
using GlpkProblem = std::unique_ptr<glp_prob, GlpkProblemDeleter>;

/// Solves one component after another; buffers are kept between them.
/// Components of at most this many counts go to the exact search before the flow.
constexpr std::size_t SearchFirstVariables = 4;

class ComponentSolver
{
public:
  ComponentSolver(const IntervalProblem& problem, const Equalities& equalities,
    const ItemNamer& variableName, const ItemNamer& equalityName, std::vector<int>& counts)
    : Problem(problem)
    , Normalized(equalities)
    , VariableName(variableName)
    , EqualityName(equalityName)
    , Counts(counts)
    , LocalIndex(problem.variables.size(), NoIndex)
  {
    glp_init_smcp(&this->SimplexParameters);
    this->SimplexParameters.msg_lev = GLP_MSG_OFF;
    this->SimplexParameters.presolve = GLP_ON;
    glp_init_iocp(&this->MilpParameters);
    this->MilpParameters.msg_lev = GLP_MSG_OFF;
    // glp_intopt starts from the simplex's optimal basis, which its own presolver would drop.
    this->MilpParameters.presolve = GLP_OFF;
    // The same answer on every run and machine: no time limits (GLPK's proximity search
    // heuristic has one of its own, so it stays off), the exact optimum, and GLPK's default
    // branching spelled out.
    this->MilpParameters.tm_lim = INT_MAX;
    this->MilpParameters.mip_gap = 0.0;
    this->MilpParameters.br_tech = GLP_BR_DTH;
    this->MilpParameters.bt_tech = GLP_BT_BLB;
    this->MilpParameters.ps_heur = GLP_OFF;
    this->MilpParameters.fp_heur = GLP_OFF;
    this->MilpParameters.cb_func = StopAtStepLimit;
    this->MilpParameters.cb_info = &this->MilpSteps;
  }
  ComponentSolver(const ComponentSolver&) = delete; // MilpParameters points into it
  ComponentSolver& operator=(const ComponentSolver&) = delete;

  /// Sets the counts of one component; true when GLPK solved it.
  bool Solve(IndexRange variables, IndexRange equalities, bool fastPaths, const ProgressCallback& progress)
  {
    if (equalities.size() == 0)
    {
      const IntervalVariable& variable = this->Problem.variables[variables[0]];
      this->Counts[variables[0]] = NearestCount(variable.target, variable.lower, variable.upper);
      return false;
    }
    if (!DivisibilityHolds(this->Normalized, equalities))
    {
      ThrowInfeasible(variables, equalities, this->VariableName, this->EqualityName);
    }
    for (std::size_t i = 0; i < variables.size(); ++i)
    {
      this->LocalIndex[variables[i]] = i;
    }
    if (fastPaths)
    {
      if (IsEqualChain(this->Normalized, equalities))
      {
        if (!this->SolveEqualChain(variables))
        {
          ThrowInfeasible(variables, equalities, this->VariableName, this->EqualityName);
        }
        return false;
      }
      auto bySearch = [&] {
        switch (this->Search.Run(this->Problem, this->Normalized, variables, equalities,
          this->LocalIndex, this->Counts))
        {
          case SearchResult::Solved:
            return true;
          case SearchResult::Infeasible:
            ThrowInfeasible(variables, equalities, this->VariableName, this->EqualityName);
          case SearchResult::Undecided:
            break;
        }
        return false;
      };
      auto byFlow = [&] {
        switch (this->SolveByFlow(variables, equalities, progress))
        {
          case FlowResult::Solved:
            return true;
          case FlowResult::Infeasible:
            ThrowInfeasible(variables, equalities, this->VariableName, this->EqualityName);
          case FlowResult::NotANetwork:
            break;
        }
        return false;
      };
      // The exact search settles the smallest components first (a map face's four counts
      // in about 2 µs, where the flow's set-up alone takes 5); larger networks are the
      // flow's (a skyline's, where it halves the assignment).
      const bool small = variables.size() <= SearchFirstVariables;
      if (small ? (bySearch() || byFlow()) : (byFlow() || bySearch()))
      {
        return false;
      }
    }
    if (fastPaths && variables.size() > MaxMilpVariables)
    {
      std::ostringstream s;
      s << "the counts of " << variables.size() << " edges form one component whose equalities are not a network "
        << "(polygon primitives among chains of maps), too large for the exact MILP solver (at most "
        << MaxMilpVariables << " counts)";
      throw ComponentTooLargeForMilp(s.str(), std::vector<std::size_t>(equalities.begin(), equalities.end()));
    }
    if (!this->SolveByMilp(variables, equalities))
    {
      ThrowInfeasible(variables, equalities, this->VariableName, this->EqualityName);
    }
    return true;
  }

private:
  /// A chain of maps as a minimum-cost flow (IntervalFlow.h), when it is a network.
  FlowResult SolveByFlow(IndexRange variables, IndexRange equalities, const ProgressCallback& progress)
  {
    std::vector<std::vector<FlowTerm>> rows;
    const DestroyedApartOnThrow<std::vector<std::vector<FlowTerm>>> rowsOnAbort(rows);
    std::vector<long long> rhs;
    const LoopProgress checks(progress, equalities.size(), 0.0, 0.0, ItemsPerAbortCheck);
    for (const std::size_t e : equalities)
    {
      checks(rows.size());
      rows.emplace_back();
      for (std::size_t t = this->Normalized.start[e]; t < this->Normalized.start[e + 1]; ++t)
      {
        rows.back().push_back({ this->LocalIndex[this->Normalized.variable[t]], this->Normalized.coefficient[t] });
      }
      rhs.push_back(this->Normalized.rhs[e]);
    }
    return SolveAsFlow(this->Problem.variables, std::vector<std::size_t>(variables.begin(), variables.end()),
      rows, rhs, this->Counts, progress);
  }

  /// All equal: sum_v w_v |x - t_v| is convex in x with its minimum at the weighted median
  /// of the targets, so the best integer is one of the two around it, clamped to the
  /// intersection of the bounds. False when the bounds do not intersect.
  bool SolveEqualChain(IndexRange variables)
  {
    int lower = std::numeric_limits<int>::min();
    int upper = Unbounded;
    double totalWeight = 0.0;
    this->WeightedTargets.clear();
    for (const std::size_t v : variables)
    {
      const IntervalVariable& variable = this->Problem.variables[v];
      lower = std::max(lower, variable.lower);
      upper = std::min(upper, variable.upper);
      this->WeightedTargets.emplace_back(variable.target, variable.weight);
      totalWeight += variable.weight;
    }
    if (lower > upper)
    {
      return false;
    }
    if (totalWeight == 0.0)
    {
      // Any count is as good: take the plain median.
      for (auto& weighted : this->WeightedTargets)
      {
        weighted.second = 1.0;
      }
      totalWeight = static_cast<double>(this->WeightedTargets.size());
    }
    std::sort(this->WeightedTargets.begin(), this->WeightedTargets.end());
    double median = this->WeightedTargets.back().first;
    double cumulative = 0.0;
    for (const auto& weighted : this->WeightedTargets)
    {
      cumulative += weighted.second;
      if (cumulative >= 0.5 * totalWeight)
      {
        median = weighted.first;
        break;
      }
    }
    auto clamped = [lower, upper](double value) {
      return value <= lower ? lower : value >= upper ? upper : static_cast<int>(value);
    };
    auto cost = [this](int count) {
      double sum = 0.0;
      for (const auto& weighted : this->WeightedTargets)
      {
        sum += weighted.second * std::abs(count - weighted.first);
      }
      return sum;
    };
    const int below = clamped(std::floor(median));
    const int above = clamped(std::floor(median) + 1.0);
    const int count = cost(below) < cost(above) ? below : above; // ties up, as for one variable
    for (const std::size_t v : variables)
    {
      this->Counts[v] = count;
    }
    return true;
  }

  /// Columns: x_v (integer), then d+_v and d-_v for each weighted v; rows: x_v - d+_v + d-_v
  /// = t_v and a chord cut for each weighted v, then the equalities; minimum of sum w (d+ +
  /// d-). False when the component is infeasible.
  bool SolveByMilp(IndexRange variables, IndexRange equalities)
  {
    const int variableCount = static_cast<int>(variables.size());
    int weightedCount = 0;
    int chordCount = 0;
    for (const std::size_t v : variables)
    {
      const IntervalVariable& variable = this->Problem.variables[v];
      if (variable.weight > 0.0)
      {
        ++weightedCount;
        chordCount += variable.target != std::floor(variable.target);
      }
    }
    GlpkProblem milp(glp_create_prob());
    glp_prob* lp = milp.get();
    glp_set_obj_dir(lp, GLP_MIN);
    glp_add_cols(lp, variableCount + 2 * weightedCount);
    glp_add_rows(lp, weightedCount + chordCount + static_cast<int>(equalities.size()));

    int row = 0;
    int deviation = variableCount; // the last deviation column so far
    for (int i = 0; i < variableCount; ++i)
    {
      const IntervalVariable& variable = this->Problem.variables[variables[i]];
      const int x = i + 1;
      glp_set_col_kind(lp, x, GLP_IV);
      if (variable.lower == variable.upper)
      {
        glp_set_col_bnds(lp, x, GLP_FX, variable.lower, variable.upper);
      }
      else if (variable.upper == Unbounded)
      {
        glp_set_col_bnds(lp, x, GLP_LO, variable.lower, 0.0);
      }
      else
      {
        glp_set_col_bnds(lp, x, GLP_DB, variable.lower, variable.upper);
      }
      if (variable.weight == 0.0)
      {
        continue;
      }
      const int above = ++deviation;
      const int below = ++deviation;
      for (const int d : { above, below })
      {
        glp_set_col_bnds(lp, d, GLP_LO, 0.0, 0.0);
        glp_set_obj_coef(lp, d, variable.weight);
      }
      const int indices[] = { 0, x, above, below };
      const double deviationRow[] = { 0.0, 1.0, -1.0, 1.0 };
      glp_set_row_bnds(lp, ++row, GLP_FX, variable.target, variable.target);
      glp_set_mat_row(lp, row, 3, indices, deviationRow);
      // |x - t| on the integers is the convex hull of its values at floor(t) and floor(t) + 1
      // and beyond: the chord between those two, d+ + d- >= f + (1 - 2f)(x - floor(t)) with
      // f = t - floor(t), is valid and makes the relaxation of this term exact. Without it
      // the relaxation sets x = t at no cost, branch and bound must fix every fractional
      // count, and a component of a few hundred map equalities runs for minutes.
      const double floorTarget = std::floor(variable.target);
      const double fraction = variable.target - floorTarget;
      if (fraction > 0.0)
      {
        // A target a rounding error from a half would give a slope of 1e-16, on which
        // GLPK's simplex loses its way (it called such a component infeasible).
        const double rawSlope = 1.0 - 2.0 * fraction;
        const double slope = std::fabs(rawSlope) < 1e-9 ? 0.0 : rawSlope;
        const double chordRow[] = { 0.0, -slope, 1.0, 1.0 };
        glp_set_row_bnds(lp, ++row, GLP_LO, fraction - slope * floorTarget, 0.0);
        glp_set_mat_row(lp, row, 3, indices, chordRow);
      }
    }
    for (const std::size_t e : equalities)
    {
      this->RowIndices.assign(1, 0);
      this->RowValues.assign(1, 0.0);
      for (std::size_t t = this->Normalized.start[e]; t < this->Normalized.start[e + 1]; ++t)
      {
        const std::size_t local = this->LocalIndex[this->Normalized.variable[t]];
        this->RowIndices.push_back(static_cast<int>(local) + 1);
        this->RowValues.push_back(static_cast<double>(this->Normalized.coefficient[t]));
      }
      const double rhs = static_cast<double>(this->Normalized.rhs[e]);
      glp_set_row_bnds(lp, ++row, GLP_FX, rhs, rhs);
      glp_set_mat_row(lp, row, static_cast<int>(this->RowIndices.size()) - 1,
        this->RowIndices.data(), this->RowValues.data());
    }

    const int simplexCode = glp_simplex(lp, &this->SimplexParameters);
    if (simplexCode == GLP_ENOPFS)
    {
      return false; // the presolver found the relaxation infeasible
    }
    if (simplexCode != 0)
    {
      throw std::runtime_error("GLPK's simplex failed (glp_simplex returned " +
        std::to_string(simplexCode) + ")");
    }
    const int simplexStatus = glp_get_status(lp);
    if (simplexStatus == GLP_NOFEAS)
    {
      return false;
    }
    if (simplexStatus != GLP_OPT)
    {
      throw std::runtime_error("GLPK's simplex ended without an optimum (status " +
        std::to_string(simplexStatus) + ")");
    }
    // An integral relaxation optimum is the integer optimum: with the chord cuts that is
    // the common case, and glp_intopt would cost more than the simplex did.
    if (this->TakeCounts(variables, equalities, [lp](int column) {
          return glp_get_col_prim(lp, column);
        }))
    {
      return true;
    }

    this->BoundNearRelaxation(lp, variables, equalities);
    this->MilpSteps = 0;
    const int milpCode = glp_intopt(lp, &this->MilpParameters);
    if (milpCode == GLP_ENOPFS)
    {
      return false;
    }
    if (milpCode == GLP_ESTOP)
    {
      const bool found = glp_mip_status(lp) == GLP_FEAS;
      throw InputError(std::string(found ? "no optimum proven" : "no integer counts found") +
        " for " + NameList(variables, this->VariableName, "variable") + " with " +
        NameList(equalities, this->EqualityName, "equality") + " within " +
        std::to_string(MilpStepLimit) + " steps of branch and bound" +
        (found ? "" : ": the equalities may have no integer solution, and bounds on the counts "
                      "would end the search"));
    }
    if (milpCode != 0)
    {
      throw std::runtime_error("GLPK's branch and bound failed (glp_intopt returned " +
        std::to_string(milpCode) + ")");
    }
    const int milpStatus = glp_mip_status(lp);
    if (milpStatus == GLP_NOFEAS)
    {
      return false;
    }
    if (milpStatus != GLP_OPT ||
      !this->TakeCounts(variables, equalities, [lp](int column) {
        return glp_mip_col_val(lp, column);
      }))
    {
      throw std::runtime_error("GLPK's branch and bound ended without integer counts that "
                               "satisfy the equalities (status " +
        std::to_string(milpStatus) + ")");
    }
    return true;
  }

  /// Proximity (Cook, Gerards, Schrijver and Tardos 1986; for separable convex objectives
  /// such as the chord-cut one, Hochbaum and Shanthikumar 1990): some integer optimum lies
  /// within n Delta of the relaxation's optimum in every count, for n counts and Delta the
  /// largest subdeterminant of the equalities, at most the product of their row norms
  /// (Hadamard). Bounding the counts there keeps an optimum and ends dives into unbounded
  /// counts: without it branch and bound ran without end on a parity a + b + c - 2k = r
  /// whose relaxation can always move a half elsewhere. Left out when the product is huge.
  void BoundNearRelaxation(glp_prob* lp, IndexRange variables, IndexRange equalities)
  {
    double hadamard = 1.0;
    for (const std::size_t e : equalities)
    {
      double squares = 0.0;
      for (std::size_t t = this->Normalized.start[e]; t < this->Normalized.start[e + 1]; ++t)
      {
        const double coefficient = static_cast<double>(this->Normalized.coefficient[t]);
        squares += coefficient * coefficient;
      }
      hadamard *= std::sqrt(squares);
    }
    const double reach = static_cast<double>(variables.size()) * std::floor(hadamard + 1e-9);
    if (!(reach <= ProximityReachLimit))
    {
      return;
    }
    for (std::size_t i = 0; i < variables.size(); ++i)
    {
      const int column = static_cast<int>(i) + 1;
      const IntervalVariable& variable = this->Problem.variables[variables[i]];
      const double relaxed = glp_get_col_prim(lp, column);
      const double lower = std::max<double>(variable.lower, std::ceil(relaxed - reach - 1e-9));
      const double upper = std::min<double>(variable.upper, std::floor(relaxed + reach + 1e-9));
      if (lower > variable.lower || upper < variable.upper)
      {
        glp_set_col_bnds(lp, column, lower == upper ? GLP_FX : GLP_DB, lower, upper);
      }
    }
    // The relaxation's basis is still optimal; glp_intopt wants it solved again.
    glp_smcp warmStart = this->SimplexParameters;
    warmStart.presolve = GLP_OFF;
    glp_simplex(lp, &warmStart);
  }

  /// Sets the counts from GLPK's column values when they are integers within the bounds
  /// that satisfy every equality exactly; false, and the counts untouched, otherwise.
  template <typename ColumnValue>
  bool TakeCounts(IndexRange variables, IndexRange equalities, ColumnValue columnValue)
  {
    this->Candidate.resize(variables.size());
    for (std::size_t i = 0; i < variables.size(); ++i)
    {
      const double value = columnValue(static_cast<int>(i) + 1);
      const double rounded = std::round(value);
      const IntervalVariable& variable = this->Problem.variables[variables[i]];
      const double tolerance = IntegralityTolerance * std::max(1.0, std::abs(value));
      if (!(std::abs(value - rounded) <= tolerance) || rounded < variable.lower ||
        rounded > variable.upper)
      {
        return false;
      }
      this->Candidate[i] = static_cast<int>(rounded);
    }
    for (const std::size_t e : equalities)
    {
      WideInteger sum = 0;
      for (std::size_t t = this->Normalized.start[e]; t < this->Normalized.start[e + 1]; ++t)
      {
        sum += static_cast<WideInteger>(this->Normalized.coefficient[t]) *
          this->Candidate[this->LocalIndex[this->Normalized.variable[t]]];
      }
      if (sum != this->Normalized.rhs[e])
      {
        return false;
      }
    }
    for (std::size_t i = 0; i < variables.size(); ++i)
    {
      this->Counts[variables[i]] = this->Candidate[i];
    }
    return true;
  }

  const IntervalProblem& Problem;
  const Equalities& Normalized;
  const ItemNamer& VariableName;
  const ItemNamer& EqualityName;
  std::vector<int>& Counts;
  std::vector<std::size_t> LocalIndex; ///< a variable's index in its component
  glp_smcp SimplexParameters;
  glp_iocp MilpParameters;
  long MilpSteps = 0;
  SmallComponentSearch Search;
  std::vector<std::pair<double, double>> WeightedTargets;
  std::vector<int> RowIndices;
  std::vector<double> RowValues;
  std::vector<int> Candidate;
};

/// Components between progress reports (and abort checks): most take microseconds.
constexpr std::size_t ComponentsPerReport = 256;

IntervalSolution Solve(const IntervalProblem& problem, const ItemNamer& variableName,
  const ItemNamer& equalityName, bool fastPaths, const ProgressCallback& progress)
{
  ValidateVariables(problem, variableName);
  const Equalities equalities = NormalizeEqualities(problem, equalityName, progress);
  const Components components = FindComponents(problem.variables.size(), equalities, progress);

  IntervalSolution solution;
  solution.counts.assign(problem.variables.size(), 0);
  solution.componentCount = components.Size();
  ComponentSolver solver(problem, equalities, variableName, equalityName, solution.counts);
  const LoopProgress componentProgress(progress, components.Size(), 0.0, 1.0, ComponentsPerReport);
  for (std::size_t c = 0; c < components.Size(); ++c)
  {
    componentProgress(c);
    // Inside one large component (a skyline's counts are one): abort checks, at its start's
    // fraction.
    const double fraction = static_cast<double>(c) / static_cast<double>(components.Size());
    const ProgressCallback within =
      progress ? ProgressCallback([&progress, fraction](double) { return progress(fraction); }) : ProgressCallback();
    if (solver.Solve(components.Variables(c), components.EqualitiesOf(c), fastPaths, within))
    {
      ++solution.milpComponentCount;
    }
  }
  for (std::size_t v = 0; v < problem.variables.size(); ++v)
  {
    const IntervalVariable& variable = problem.variables[v];
    solution.objective += variable.weight * std::abs(solution.counts[v] - variable.target);
  }
  return solution;
}

} // namespace

IntervalSolution SolveIntervals(const IntervalProblem& problem, const ItemNamer& variableName,
  const ItemNamer& equalityName, const ProgressCallback& progress)
{
  return Solve(problem, variableName, equalityName, true, progress);
}

IntervalSolution SolveIntervalsByMilp(const IntervalProblem& problem,
  const ItemNamer& variableName, const ItemNamer& equalityName, const ProgressCallback& progress)
{
  return Solve(problem, variableName, equalityName, false, progress);
}

void ReleaseSolverMemory()
{
  glp_free_env();
}

} // namespace ags
