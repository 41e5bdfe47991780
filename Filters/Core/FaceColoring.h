// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file FaceColoring.h
 * @brief A few colours for many virtual faces: neighbours get different ones, so that a
 * categorical colour map of a handful of entries tells every virtual face from those beside
 * it however many there are (the 10^5 skyline has 45,000).
 */
#ifndef ags_FaceColoring_h
#define ags_FaceColoring_h

#include "Progress.h"

#include <cstddef>
#include <vector>

namespace ags
{

/// A colour 0, 1, 2, … per polygon such that two polygons sharing an edge (two points
/// consecutive in both, in either direction) differ; a polygon that walks an edge both
/// ways (a bridge) is no neighbour of itself. Greedy in smallest-last order (Matula and
/// Beck): it uses at most one colour more than the degeneracy of the neighbour graph, so
/// at most 6 on the virtual faces of planar faces, whose neighbour graph is planar.
/// Colours are numbered in the order the polygons first take them (polygon 0 has colour
/// 0). They depend only on which polygons are neighbours, and on their order, not on the
/// point ids: stage 3 and stage 4 colour a partition alike. The ids should be dense (a
/// face's local ids): the edges are bucketed by id. O(m + e log n) for m polygon edges and
/// e neighbour pairs among n polygons. Reports to `progress` between its steps (a 10^6-vertex
/// face's 900,000 virtual faces take some 0.3 s); throws Aborted when it asks to stop.
std::vector<int> ColorNeighbours(
  const std::vector<std::vector<std::size_t>>& polygons, const ProgressCallback& progress = {});

} // namespace ags

#endif
