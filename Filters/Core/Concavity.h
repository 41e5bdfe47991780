// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file Concavity.h
 * @brief Stage 1 of the method (paper 5.1, 5.2): discretize each loop at the detection
 * spacing, measure the interior angle at every node, mark reflex corners, and insert one
 * virtual reflex vertex on each concave bend.
 */
#ifndef ags_Concavity_h
#define ags_Concavity_h

#include "Faces.h"
#include "InputBoundary.h"

#include <cstddef>
#include <vector>

namespace ags
{

/// Point classification shared by all stages (the `VertexKind` array).
enum class VertexKind : unsigned char
{
  Boundary = 0,      ///< a plain boundary node
  Corner = 1,        ///< a geometric vertex that is not reflex
  Reflex = 2,        ///< a reflex corner
  VirtualReflex = 3, ///< inserted on a concave bend
  Pair = 4,          ///< far end of a split line
  Interior = 5,      ///< split lines crossing inside the face
  Bridge = 6         ///< end of a bridge joining a hole to the outer loop
};

struct ConcavityOptions
{
  double elementSize = 1.0;
  double detectionSizeFactor = 0.7; ///< detection spacing = factor × element size
  double angleTolerance = 60.0;     ///< θ in degrees: reflex when φ > 270° − θ
  double featureAngle = 30.0;       ///< a point turning more than this (degrees) is a corner
  std::size_t maximumNodeCount = 10000000; ///< refuse discretizations larger than this
  unsigned threads = 0; ///< faces marked on this many threads at once; 0: one per core
};

struct BoundaryNode
{
  Point2 position;
  VertexKind kind = VertexKind::Boundary;
  double interiorAngle = 180.0; ///< φ in degrees, on the face side
};

struct MarkedLoop
{
  std::size_t inputLoop = 0;
  bool isHole = false;
  std::vector<BoundaryNode> nodes; ///< in loop order, starting at a corner when there is one
  /// The input point nodes[0] lies on (an index into InputLoop::points), and whether the
  /// loop runs against the input's point order; stage 1 sets them.
  std::size_t firstInputPoint = 0;
  bool reversedInput = false;
  std::vector<InputPlace> inputPlaces; ///< per node, from stage 1 (empty in later stages)
};

struct MarkedFace
{
  long long faceId = 0;
  PlaneFrame frame;
  std::vector<MarkedLoop> loops;
};

struct ConcavityResult
{
  std::vector<MarkedFace> faces;
  std::size_t cornerCount = 0;        ///< all corners, reflex or not
  std::size_t reflexCornerCount = 0;  ///< real reflex vertices
  std::size_t virtualReflexCount = 0; ///< virtual reflex vertices on bends
  std::size_t ReflexCount() const { return reflexCornerCount + virtualReflexCount; }
};

/// The reflex rule of eqn (3).
inline bool IsReflex(double interiorAngle, double angleTolerance)
{
  return interiorAngle > 270.0 - angleTolerance;
}

/// Throws InputError when an option is out of its documented range.
void CheckOptions(const ConcavityOptions& options);

/// Runs stage 1 on validated faces (see BuildFaces). Throws InputError for options out of
/// range and when the discretization would need more than options.maximumNodeCount nodes.
ConcavityResult MarkConcavity(const std::vector<Face>& faces, const ConcavityOptions& options,
  const ProgressCallback& progress = {});

} // namespace ags

#endif
