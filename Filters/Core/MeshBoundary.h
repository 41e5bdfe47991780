// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file MeshBoundary.h
 * @brief The boundary of a quad mesh as closed walks, and where each of its nodes lies on
 * the input boundary: what the input's own arrays need to reach the mesh's boundary nodes
 * and edges.
 */
#ifndef ags_MeshBoundary_h
#define ags_MeshBoundary_h

#include "Geometry.h"
#include "InputBoundary.h"
#include "Transfinite.h"

#include <cstddef>
#include <functional>
#include <vector>

namespace ags
{

/// A closed walk along a quad mesh's boundary with the mesh on its left (counter-clockwise
/// quads: round outer loops counter-clockwise, round holes clockwise, as stage 1's loops
/// run): its nodes in order, and the quad beside each edge (from nodes[k] to the next, the
/// last back to the first).
struct BoundaryCycle
{
  std::vector<std::size_t> nodes;
  std::vector<std::size_t> quads;
};

/// The edges of counter-clockwise `quads` that only one quad has, chained into cycles, each
/// from its lowest node, in the order of those nodes. Only edges between two nodes marked
/// `onBoundary` are looked at. Throws std::logic_error where the boundary branches, which a
/// mesh of simple faces cannot do.
std::vector<BoundaryCycle> BoundaryCycles(const std::vector<Quad>& quads, const std::vector<unsigned char>& onBoundary);

/// A place on the input boundary: arclength `s` along loop `loop`; loop < 0 for none.
struct BoundaryPlace
{
  long long loop = -1;
  double s = 0.0;
};

/// Where the nodes of a cycle lie on the input boundary (one place per cycle.nodes):
/// `known` gives the places of the nodes that have one (the stage 1–3 vertices), the others
/// are found on the input between the known places before and after them
/// (InputBoundary::Follow, from the nodes' `position`s). A cycle with no known place gets
/// none. Throws std::logic_error when two known places next to each other are on different
/// loops: a boundary cycle runs along one loop.
std::vector<BoundaryPlace> PlaceCycle(const InputBoundary& boundary, const BoundaryCycle& cycle,
  const std::function<BoundaryPlace(std::size_t)>& known, const std::function<Vec3(std::size_t)>& position);

} // namespace ags

#endif
