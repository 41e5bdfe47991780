// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file VirtualEdgeCheck.h
 * @brief Before stage 3 walks a diagram it did not build: every split line and bridge must
 * run inside the face, by CGAL's exact predicates.
 */
#ifndef ags_VirtualEdgeCheck_h
#define ags_VirtualEdgeCheck_h

#include "Geometry.h"
#include "InputError.h"

#include <cstddef>
#include <string>
#include <vector>

namespace ags
{

/// Throws InputError naming the first virtual edge that leaves the face: one whose piece
/// touches the boundary anywhere but at its own ends, or that leaves a boundary node
/// outside the face (not strictly inside the face's angle there). `loops` and
/// `virtualEdges` are point ids as for BuildVirtualFaces; `edgeName` names the edges and
/// `placeName` places.
void CheckVirtualEdgesInside(const std::vector<Point2>& points,
  const std::vector<std::vector<std::size_t>>& loops,
  const std::vector<std::vector<std::size_t>>& virtualEdges, const ItemNamer& edgeName,
  const PlaceNamer& placeName = {});

} // namespace ags

#endif
