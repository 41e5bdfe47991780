// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file VirtualTopology.h
 * @brief Stage 3 of the method (paper 6, Algorithm II): the light virtual topology of a
 * face cut by its notch diagram, walked into virtual faces.
 *
 * Vertices are the boundary nodes (with the pair vertices) and the interior vertices where
 * virtual edges cross; sub-edges are the boundary pieces between consecutive nodes, used
 * once, from the face side; virtual edges (split lines and bridges) are used once from each
 * side. The walk leaves each vertex by the edge that turns least to the right of the way it
 * came, so every virtual face is traced counter-clockwise with the face on its left. Convex
 * neighbours whose union is convex are then merged (maximality), round by round, with the
 * result of walking again after each round (the faces are walked once, and merged in place).
 */
#ifndef ags_VirtualTopology_h
#define ags_VirtualTopology_h

#include "Geometry.h"
#include "InputError.h"
#include "Progress.h"

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace ags
{

struct VirtualFace
{
  std::vector<std::size_t> vertices; ///< counter-clockwise, into VirtualTopologyResult::points
  double area = 0.0;
  int logicalSides = 0; ///< corners turning by more than the side angle tolerance
  bool convex = true;   ///< no interior angle above 180° + the tolerance
  double maxInteriorAngle = 0.0;
};

struct VirtualTopologyResult
{
  std::vector<Point2> points; ///< the input points, then the interior vertices added
  std::vector<VirtualFace> faces;
  std::size_t interiorVertexCount = 0;
};

/// Walks the virtual faces of one face. `points` become the result's first points (moved
/// there: a caller done with them passes them by std::move, and holds no copy beside the
/// walk). `loops` lists each loop's point ids in loop order
/// (outer counter-clockwise, holes clockwise, the closing id not repeated); `virtualEdges`
/// lists each split line or bridge as a polyline of point ids. Crossing virtual edges are
/// split where they cross. A face's corner is where its boundary turns by more than
/// `cornerAngle` (degrees): the corners cut it into logical sides; it is convex when no
/// interior angle exceeds 180° + `convexTolerance`. Throws InputError for a virtual edge
/// that dangles (an end on neither a loop nor another virtual edge) or a walk that does not
/// close into a face.
/// `edgeName` (optional) names each virtual edge in messages, e.g. "input cell 12", and
/// `placeName` places, e.g. by their (x, y, z) in space.
/// Reports progress after each pass; throws Aborted when `progress` asks to stop. The
/// edges' order around each vertex and the faces' angles are found on `threads` threads (0:
/// one per core); the result does not depend on their number.
VirtualTopologyResult BuildVirtualFaces(std::vector<Point2> points,
  const std::vector<std::vector<std::size_t>>& loops,
  const std::vector<std::vector<std::size_t>>& virtualEdges, double cornerAngle,
  double convexTolerance, const ItemNamer& edgeName = {}, const PlaceNamer& placeName = {},
  const ProgressCallback& progress = {}, unsigned threads = 1);

} // namespace ags

#endif
