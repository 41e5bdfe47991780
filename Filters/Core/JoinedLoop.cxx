// SPDX-License-Identifier: GPL-3.0-or-later
#include "JoinedLoop.h"

#include "InputError.h"

#include <algorithm>
#include <string>
#include <unordered_map>

namespace ags
{
namespace
{
/// Where a join leaves a loop for a loop further from the outer one.
struct Detour
{
  std::size_t position; ///< in the parent loop
  std::size_t join;
  bool reversed;        ///< the join's path runs from the child to the parent
};
}

std::vector<std::size_t> JoinedLoop(const std::vector<std::vector<std::size_t>>& loops,
  const std::vector<LoopJoin>& joins)
{
  std::vector<std::unordered_map<std::size_t, std::size_t>> position(loops.size());
  for (std::size_t l = 0; l < loops.size(); ++l)
  {
    for (std::size_t k = 0; k < loops[l].size(); ++k)
    {
      position[l].emplace(loops[l][k], k);
    }
  }
  auto positionOf = [&](std::size_t loop, std::size_t id, std::size_t join) {
    const auto found = position.at(loop).find(id);
    if (found == position[loop].end())
    {
      throw InputError("the line joining loops " + std::to_string(joins[join].from) + " and " +
        std::to_string(joins[join].to) + " does not end on loop " + std::to_string(loop));
    }
    return found->second;
  };
  std::vector<std::vector<std::size_t>> joinsAt(loops.size());
  for (std::size_t j = 0; j < joins.size(); ++j)
  {
    joinsAt.at(joins[j].from).push_back(j);
    joinsAt.at(joins[j].to).push_back(j);
  }

  // Breadth-first from the outer loop: each hole's detour leaves from the loop that
  // reached it first, at the node its join ends on.
  std::vector<std::vector<Detour>> detours(loops.size());
  std::vector<std::size_t> entry(loops.size(), 0); // the position a hole is entered at
  std::vector<bool> reached(loops.size(), false);
  std::vector<std::size_t> queue{ 0 };
  reached[0] = true;
  for (std::size_t q = 0; q < queue.size(); ++q)
  {
    const std::size_t parent = queue[q];
    for (std::size_t j : joinsAt[parent])
    {
      const bool reversed = joins[j].to == parent;
      const std::size_t child = reversed ? joins[j].from : joins[j].to;
      if (reached[child])
      {
        continue;
      }
      reached[child] = true;
      queue.push_back(child);
      const auto& path = joins[j].path;
      detours[parent].push_back(
        { positionOf(parent, reversed ? path.back() : path.front(), j), j, reversed });
      entry[child] = positionOf(child, reversed ? path.front() : path.back(), j);
    }
  }
  const auto unreached = std::find(reached.begin(), reached.end(), false);
  if (unreached != reached.end())
  {
    throw InputError("hole loop " + std::to_string(unreached - reached.begin()) +
      " is joined to the outer loop by no line");
  }
  for (auto& list : detours)
  {
    std::stable_sort(list.begin(), list.end(),
      [](const Detour& a, const Detour& b) { return a.position < b.position; });
  }

  // Walk each loop from its entry round to it again, taking the detours on the way; an
  // explicit stack, since holes may be joined in long chains.
  struct Frame
  {
    std::size_t loop;
    std::size_t step = 0;   ///< nodes walked so far
    std::size_t detour = 0; ///< the next detour to take, in walking order
    std::size_t firstDetour = 0;
  };
  std::vector<std::size_t> joined;
  std::vector<Frame> stack;
  auto enter = [&](std::size_t loop) {
    Frame frame{ loop };
    // Detours in walking order start at the first one at or after the entry.
    const auto& list = detours[loop];
    frame.firstDetour = static_cast<std::size_t>(
      std::lower_bound(list.begin(), list.end(), entry[loop],
        [](const Detour& d, std::size_t p) { return d.position < p; }) - list.begin());
    stack.push_back(frame);
  };
  std::vector<const Detour*> returning; // the detour each frame above the outer one came by
  enter(0);
  while (!stack.empty())
  {
    Frame& frame = stack.back();
    const auto& loop = loops[frame.loop];
    const auto& list = detours[frame.loop];
    const std::size_t here = (entry[frame.loop] + frame.step) % loop.size();
    if (frame.step == loop.size())
    {
      joined.push_back(loop[here]); // back at the entry
      stack.pop_back();
      if (!returning.empty())
      {
        const Detour& back = *returning.back();
        returning.pop_back();
        const auto& path = joins[back.join].path;
        // The join walked back, from the hole's end to the node the detour left from.
        if (back.reversed)
        {
          joined.insert(joined.end(), path.begin() + 1, path.end());
        }
        else
        {
          joined.insert(joined.end(), path.rbegin() + 1, path.rend());
        }
      }
      continue;
    }
    if (frame.detour < list.size())
    {
      const Detour& next = list[(frame.firstDetour + frame.detour) % list.size()];
      if (next.position == here)
      {
        ++frame.detour;
        if (joined.empty() || joined.back() != loop[here])
        {
          joined.push_back(loop[here]);
        }
        const auto& path = joins[next.join].path;
        const std::size_t child = next.reversed ? joins[next.join].from : joins[next.join].to;
        // Out along the join to the hole, without its ends (the hole's walk adds its own).
        if (next.reversed)
        {
          joined.insert(joined.end(), path.rbegin() + 1, path.rend() - 1);
        }
        else
        {
          joined.insert(joined.end(), path.begin() + 1, path.end() - 1);
        }
        returning.push_back(&next);
        enter(child);
        continue;
      }
    }
    if (joined.empty() || joined.back() != loop[here])
    {
      joined.push_back(loop[here]);
    }
    ++frame.step;
  }
  return joined;
}

} // namespace ags
