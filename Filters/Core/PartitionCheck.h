// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file PartitionCheck.h
 * @brief An exact check that polygons partition a face: each is simple and
 * counter-clockwise, their areas sum to the face's, every boundary sub-edge belongs to one
 * of them and every other edge to two (one from each side), and no two overlap (their
 * interiors share no point, by CGAL's exact predicates).
 */
#ifndef ags_PartitionCheck_h
#define ags_PartitionCheck_h

#include "Geometry.h"

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace ags
{

/// `loops` are the face's loops as point ids (outer counter-clockwise, holes clockwise, the
/// closing id not repeated), `polygons` the parts, counter-clockwise. A part may walk an
/// edge both ways (a bridge to a hole inside it); it is then simple but for that edge.
/// Returns the first problem found, naming the parts by index, or an empty string.
/// (When every part is simple and counter-clockwise and the edges are used as above, the
/// parts' winding numbers sum to the face's, so no two can overlap; the exact overlap test
/// runs last all the same, and it is what sees a part that walks a bridge both ways.)
std::string CheckPartition(const std::vector<Point2>& points,
  const std::vector<std::vector<std::size_t>>& loops,
  const std::vector<std::vector<std::size_t>>& polygons);

/// The first two polygons (indices, in increasing order) whose interiors share a point, by
/// CGAL's exact predicates, or {NoPart, NoPart}. Polygons run counter-clockwise and may walk
/// an edge both ways.
constexpr std::size_t NoPart = static_cast<std::size_t>(-1);
std::pair<std::size_t, std::size_t> FirstOverlap(const std::vector<Point2>& points,
  const std::vector<std::vector<std::size_t>>& polygons);

} // namespace ags

#endif
