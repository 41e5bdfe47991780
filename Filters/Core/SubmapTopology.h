// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file SubmapTopology.h
 * @brief The mesher's virtual topology (paper 6 and 7): vertices, edges between them and
 * virtual faces as cycles of edge uses, with each face's logical corners picked for a
 * map (4 sides) or a polygon primitive (3, 5, 6 … sides around a centre node).
 *
 * It is built from the virtual faces of stage 3, given as counter-clockwise cycles of
 * point ids over one point set, so that faces sharing a split line — or, later, faces of
 * a model sharing an edge — share the edge and its element count.
 */
#ifndef ags_SubmapTopology_h
#define ags_SubmapTopology_h

#include "Geometry.h"
#include "Progress.h"

#include <cstddef>
#include <vector>

namespace ags
{

/// A chain of points between two topology vertices (a boundary sub-edge, a split line, a
/// bridge, or a piece of one where it was split).
struct TopologyEdge
{
  std::vector<std::size_t> points; ///< from the start vertex to the end vertex
  double length = 0.0;
  int useCount = 0; ///< 1 on the face's boundary, 2 inside (a bridge walked both ways: 2)
};

struct EdgeUse
{
  std::size_t edge = 0;
  bool forward = true; ///< walked from its first point to its last
};

enum class PatchType
{
  Map,      ///< four logical sides, transfinite interpolation
  Polygon,  ///< three, five or more sides around a centre node (midpoint subdivision)
};

struct TopologyFace
{
  std::vector<EdgeUse> uses;      ///< counter-clockwise, face on the left
  std::vector<double> angles;     ///< interior angle (degrees) at the start of each use, at the mesh's scale
  /// Indices into `uses` where a logical side starts (the picked corners), in order.
  std::vector<std::size_t> corners;
  PatchType type = PatchType::Map;
};

struct SubmapTopology
{
  std::vector<Point2> points; ///< the input points, then points added where edges were split
  std::vector<bool> isVertex; ///< per point
  std::vector<TopologyEdge> edges;
  std::vector<TopologyFace> faces; ///< one per input cycle, same order
};

/// Builds the topology. A point is a vertex when `vertexHint[p]` is set (a stage 1–3
/// vertex: corner, reflex, pair, interior or bridge vertex) or when it meets other than
/// two edges. Faces with fewer than three vertices get vertices inserted at the middle of
/// their longest edges. Each interior angle is measured at the mesh's scale: towards the
/// points `angleScale` along the edges (at most half of each), as the cells at the vertex
/// will see it, since a fillet finer than a cell is a corner to them, and a vertex in a
/// large arc a side. Reports progress every thousand faces or so; throws Aborted when
/// `progress` asks to stop.
SubmapTopology BuildSubmapTopology(const std::vector<Point2>& points,
  const std::vector<bool>& vertexHint, const std::vector<std::vector<std::size_t>>& cycles,
  double angleScale, const ProgressCallback& progress = {});

/// Picks each face's logical corners and its patch type, to keep the cells closest to
/// squares: every choice of k corners (a map for k = 4, a polygon primitive otherwise) is
/// scored by the cell angles it leads to — a corner keeps its angle, a side vertex splits
/// its angle between two cells, a polygon primitive's centre splits 360° in k and is an
/// irregular node — and the cheapest wins. A map whose opposite sides differ by more than
/// twice also pays for their ratios (its grid would fan towards the short side): its four
/// corners are then searched among the likeliest vertices with those lengths. Faces with
/// `noMap[f]` set get the cheapest polygon primitive (where maps' counts cannot agree);
/// faces of four vertices or more with `mapOnly[f]` set, and not `noMap[f]`, get the
/// cheapest map (where primitives' spokes among chains of maps leave the counts no network).
/// Reports to `progress` every few thousand faces (900,000 take some 0.2 s); throws Aborted
/// when it asks to stop.
void PickCorners(SubmapTopology& topology, const std::vector<bool>& noMap = {}, const std::vector<bool>& mapOnly = {},
  const ProgressCallback& progress = {});

/// The cost PickCorners gives one cell angle (degrees): 1 − sin for a convex angle, more
/// for a reflex one, so that a corner of 180° or a side vertex of 90° are shunned.
double CellAnglePenalty(double degrees);

/// Points of edge `use` in walking order.
std::vector<std::size_t> PointsOfUse(const SubmapTopology& topology, const EdgeUse& use);

} // namespace ags

#endif
