// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file LoopNesting.h
 * @brief Which loop directly encloses each of a set of simple, pairwise disjoint loops: one
 * plane sweep over all their edges, decided by exact predicates.
 */
#ifndef ags_LoopNesting_h
#define ags_LoopNesting_h

#include "Geometry.h"

#include <cstddef>
#include <limits>
#include <vector>

namespace ags
{

/// LoopNesting::enclosing of a loop that no other loop encloses.
constexpr std::size_t NoEnclosingLoop = std::numeric_limits<std::size_t>::max();

struct LoopNesting
{
  std::vector<std::size_t> enclosing; ///< per loop: the innermost other loop around it
  std::vector<std::size_t> depth;     ///< per loop: how many loops enclose it
};

/// How the loops nest. They must be simple polygons that neither touch nor cross one
/// another (BuildFaces checks that first), in either orientation. mayEnclose[l] tells
/// whether loop l's bounding box holds another loop's: only those loops' edges are swept,
/// and of them only those that pass a loop's first vertex (a plate's many holes and its
/// large rim so cost little). O(n log n) in the number of vertices.
LoopNesting NestLoops(
  const std::vector<const std::vector<Point2>*>& loops, const std::vector<bool>& mayEnclose);

} // namespace ags

#endif
