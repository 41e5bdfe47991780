// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file SubmapVertices.h
 * @brief Which points stage 4 takes for the vertices of its topology, and its mesh of a
 * face with them: vtkSubmapTFIMesher meshes so, and the fuzz target, so that it tests what
 * the plugin does.
 */
#ifndef ags_SubmapVertices_h
#define ags_SubmapVertices_h

#include "SubmapMesher.h"

#include <cmath>
#include <cstddef>
#include <vector>

namespace ags
{

/// Whether a plain boundary point with this interior angle (degrees) is a vertex of stage
/// 4's topology too: it turns by more than the FeatureAngle, as stage 3 counts corners
/// (LogicalSides). A fillet whose radius is below the element size turns by little at each
/// input point (no stage-1 corner) but sharply at a node of its discretization; a map or
/// primitive corner on a straight side, where the vertices would be too few, makes flat quads.
inline bool TurnsSharply(double interiorAngle, double featureAngle)
{
  return std::fabs(180.0 - interiorAngle) > featureAngle;
}

/// MeshSubmap with the points that turn sharply (`sharpTurns`) as vertices besides those of
/// stages 1–3 (`stageVertices`); where they make the face unmeshable (an InputError: mostly
/// no integer interval assignment, a cycle of maps whose sides cannot all agree), with the
/// stages' vertices alone, as stage 3 gave them, whose error is then the face's.
SubmapMesh MeshSubmapWithSharpTurns(const std::vector<Point2>& points, const std::vector<bool>& stageVertices,
  const std::vector<bool>& sharpTurns, const std::vector<std::vector<std::size_t>>& cycles,
  const SubmapOptions& options, const EdgeDescriber& describe = {}, const ItemNamer& faceName = {},
  const ItemNamer& pointName = {}, const PlaceNamer& placeName = {}, const ProgressCallback& progress = {});

} // namespace ags

#endif
