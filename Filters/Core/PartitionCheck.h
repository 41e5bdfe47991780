// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file PartitionCheck.h
 * @brief An exact check that polygons partition a face: each is simple and
 * counter-clockwise, their areas sum to the face's, every boundary sub-edge belongs to one
 * of them and every other edge to two (one from each side, neither of them a boundary
 * sub-edge), and no two overlap (their interiors share no point, by CGAL's exact predicates).
 */
#ifndef ags_PartitionCheck_h
#define ags_PartitionCheck_h

#include "Geometry.h"
#include "Progress.h"

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace ags
{

/// How much of the exact pairwise overlap test CheckPartition runs.
enum class OverlapTest
{
  /// Only where a part walks an edge both ways. When every part is simple, the other
  /// checks prove that none overlap: the parts' boundaries sum to the face's, so their
  /// winding numbers, each 0 or 1, sum to the face's, 1 inside and 0 outside.
  WhereUnproven,
  EveryPair, ///< every pair whose boxes meet: the direct evidence, for tests
};

/// `loops` are the face's loops as point ids (outer counter-clockwise, holes clockwise, the
/// closing id not repeated), `polygons` the parts, counter-clockwise. A part may walk an
/// edge both ways (a bridge to a hole inside it); it is then simple but for that edge.
/// Returns the first problem found, naming the parts by index, or an empty string.
/// Reports progress every few thousand parts; throws Aborted when `progress` asks to stop.
/// Each part's own checks (orientation, simplicity) run on `threads` threads (0: one per
/// core); the problem reported does not depend on their number.
std::string CheckPartition(const std::vector<Point2>& points,
  const std::vector<std::vector<std::size_t>>& loops,
  const std::vector<std::vector<std::size_t>>& polygons,
  OverlapTest overlapTest = OverlapTest::WhereUnproven, const ProgressCallback& progress = {},
  unsigned threads = 1);

/// Whether a polygon repeats a point: it walks an edge both ways (a bridge), and is simple
/// but for that edge at best. CheckPartition does not test such a part's edges against each
/// other: a line that leaves the face may make one (see CheckVirtualEdgesInside).
bool WalksAnEdgeBothWays(const std::vector<std::size_t>& polygon);

/// The first two polygons (indices, in increasing order) whose interiors share a point, by
/// CGAL's exact predicates, or {NoPart, NoPart}. Polygons run counter-clockwise and may walk
/// an edge both ways.
constexpr std::size_t NoPart = static_cast<std::size_t>(-1);
std::pair<std::size_t, std::size_t> FirstOverlap(const std::vector<Point2>& points,
  const std::vector<std::vector<std::size_t>>& polygons);

} // namespace ags

#endif
