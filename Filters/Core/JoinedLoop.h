// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file JoinedLoop.h
 * @brief The single loop of a multiloop face (paper 5.5): the outer loop walked with a
 * detour into every hole along the lines that join it, each joining line walked there and
 * back, so that its nodes are visited twice.
 */
#ifndef ags_JoinedLoop_h
#define ags_JoinedLoop_h

#include <cstddef>
#include <vector>

namespace ags
{

/// A line joining two loops: `path` runs from a node of loop `from` to a node of loop `to`.
struct LoopJoin
{
  std::size_t from = 0;
  std::size_t to = 0;
  std::vector<std::size_t> path;
};

/// `loops` lists each loop's point ids in loop order (the outer loop first, the closing id
/// not repeated). Joins reach the holes over a breadth-first spanning tree from the outer
/// loop; the joined loop starts and ends at the outer loop's first id. Throws InputError
/// naming a hole that no join reaches, or a join whose ends are not on its loops.
std::vector<std::size_t> JoinedLoop(const std::vector<std::vector<std::size_t>>& loops,
  const std::vector<LoopJoin>& joins);

} // namespace ags

#endif
