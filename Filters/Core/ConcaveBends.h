// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file ConcaveBends.h
 * @brief Splits virtual faces at their concave bends, before they are meshed.
 *
 * A concave bend is a run of boundary points, none a vertex, each turning away from the
 * face by less than the reflex rule of stage 1 but together by a right angle or so: a
 * fillet that stage 1 found mild at the element size, or the quarter of a circular hole
 * beside a plate's corner. No map or primitive meshes such a face well (the bend acts
 * as a reflex corner spread out). So the bend's middle becomes a vertex, and the straight
 * continuations of the boundary before and after the bend run from it into the face, to
 * the first boundary they meet: the face falls into pieces that are convex or nearly so,
 * one of them the block in the bend's corner.
 */
#ifndef ags_ConcaveBends_h
#define ags_ConcaveBends_h

#include "Geometry.h"

#include <cstddef>
#include <vector>

namespace ags
{

struct BendSplit
{
  std::vector<Point2> points;                   ///< the input points, then those added
  std::vector<bool> vertexHint;                 ///< per point
  std::vector<std::vector<std::size_t>> cycles; ///< counter-clockwise
  std::vector<std::size_t> origin;              ///< per cycle: the input cycle it is part of
};

/// Splits the cycles at every concave bend that turns by `minimumTurn` degrees or more.
/// A continuation that meets the boundary within `snapDistance` of a vertex ends there;
/// otherwise a point is inserted where it meets it, in every cycle along that segment.
BendSplit SplitConcaveBends(std::vector<Point2> points, std::vector<bool> vertexHint,
  std::vector<std::vector<std::size_t>> cycles, double minimumTurn, double snapDistance);

} // namespace ags

#endif
