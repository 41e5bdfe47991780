// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file SubmapMesher.h
 * @brief Stage 4 of the method (paper 7): an all-quad submap mesh of a face's virtual
 * faces, conforming across their shared edges.
 *
 * The virtual faces become a SubmapTopology; each gets its logical corners (a map, or a
 * polygon primitive around a centre node); one integer interval assignment over all edges
 * (IntervalAssignment) makes opposite sides agree; nodes are placed along each edge by its
 * target size, with the grid lines of every chain of maps lined up (a node whose grid line
 * meets a vertex of the topology goes where that vertex projects onto its edge), so that
 * the lines of rectilinear blocks are straight; each map is filled by transfinite
 * interpolation (a linear Coons patch), each primitive by one patch per corner. Patches
 * whose cells come out poor are improved by a constrained smoother that moves only their
 * interior nodes. Virtual faces with a concave bend are split at it first, round faces into an O-grid (PatchSplits);
 * a face that still folds is meshed again cut at a vertex of 190-230 degrees near the fold.
 */
#ifndef ags_SubmapMesher_h
#define ags_SubmapMesher_h

#include "Geometry.h"
#include "InputError.h"
#include "Progress.h"
#include "SubmapTopology.h"
#include "Transfinite.h"

#include <cstddef>
#include <functional>
#include <vector>

namespace ags
{

/// What the caller knows of one topology edge beyond its chain of points: the curve its
/// nodes go on, the target sizes at its two ends, and a frozen count.
struct EdgeDescription
{
  std::vector<Point2> curve; ///< from its start vertex to its end vertex
  double startSize = 0.0;    ///< target element sizes at its ends (> 0)
  double endSize = 0.0;
  /// How much its count matters beside others': a size the user gave weighs more than the
  /// global size, so that opposite sides take the user's count.
  double importance = 1.0;
  /// Edges sharing a frozen group >= 0 together get exactly `frozenCount` segments.
  long long frozenGroup = -1;
  int frozenCount = 0;
};

/// Describes the edge with this chain of points (start vertex first; ids past the input's
/// points are points the mesher added, at `positions`, one per chain point); `onBoundary`
/// when one virtual face uses it (a piece of the face's boundary, walked in its loop's
/// direction), not when two do (a split line or bridge). A point the mesher added at an end
/// of a boundary edge (where a bend's split line meets the boundary) moves to that end of
/// the edge's curve.
using EdgeDescriber = std::function<EdgeDescription(
  const std::vector<std::size_t>& chain, const std::vector<Point2>& positions, bool onBoundary)>;

struct SubmapOptions
{
  double elementSize = 1.0;
  /// Patches whose smallest scaled Jacobian is below this are smoothed.
  double smoothingThreshold = 0.5;
  int smoothingIterations = 100;
  /// Concave bends turning by this many degrees or more are split, convex ones get a
  /// vertex at their middle (PatchSplits.h).
  double bendTurn = 60.0;
  /// Check first that the cycles partition a face (PartitionCheck.h): given by hand, they
  /// might not conform (a T-junction), overlap, or not be simple.
  bool verifyInput = true;
  /// The most mesh nodes the face may get: an element size so small that the mesh would
  /// need more is an error, before any node is allocated (at most INT_MAX: counts are int).
  std::size_t maximumNodeCount = 50000000;
};

struct SubmapEdgeCount
{
  std::size_t startNode = 0; ///< the mesh nodes at its end vertices
  std::size_t endNode = 0;
  double length = 0.0;
  double target = 0.0;
  int count = 0;
};

struct SubmapMesh
{
  std::vector<Point2> nodes;
  /// The first nodes are the topology's vertices: the input point each is, or -1 where the
  /// mesher added it. The nodes after them are none.
  std::vector<long long> vertexSource;
  std::vector<unsigned char> onBoundary;   ///< on an edge used by one virtual face
  std::vector<Quad> quads;                 ///< counter-clockwise
  /// Per face meshed (the input cycles, split at bends and into O-grids): the end of its
  /// quads in `quads` (they follow each other) and the input cycle it is part of.
  std::vector<std::size_t> faceQuadEnd;
  std::vector<std::size_t> faceOrigin;
  std::vector<unsigned char> smoothed;     ///< per quad: moved by the smoother
  /// Per face meshed: its quads still flat or inverted (scaled Jacobian <= 0) after the
  /// smoother, which untangles what it can.
  std::vector<std::size_t> faceInvertedQuads;
  std::vector<SubmapEdgeCount> edges;
  std::vector<PatchType> faceTypes;        ///< per face meshed (input cycles split at bends)
  std::size_t componentCount = 0;          ///< independent interval-assignment components
  /// Wall seconds per phase, for benchmarks: the partition check, the splits and the
  /// topology with its corners, the interval assignment, node placement, and the fill
  /// with its smoothing.
  struct Seconds
  {
    double check = 0.0;
    double topology = 0.0;
    double assignment = 0.0;
    double placement = 0.0;
    double fill = 0.0;
  } seconds;
};

/// Meshes one face given by its virtual faces: `cycles` are counter-clockwise point-id
/// cycles over `points` (in the face's 2D frame), `vertexHint` marks the stage 1–3
/// vertices. `describe` may be empty: edges then follow their chains at elementSize.
/// Throws InputError for a topology it cannot mesh, infeasible frozen counts or a mesh past
/// options.maximumNodeCount (checked on the targets before the interval assignment, and on
/// its counts before any node is placed), naming
/// the virtual faces (by `faceName`, e.g. "virtual face 12") and the edges (by their end
/// points, through `pointName`, e.g. "input point 40", or where the mesher added them, by
/// `placeName`); Aborted when `progress` asks to stop.
SubmapMesh MeshSubmap(const std::vector<Point2>& points, const std::vector<bool>& vertexHint,
  const std::vector<std::vector<std::size_t>>& cycles, const SubmapOptions& options,
  const EdgeDescriber& describe = {}, const ItemNamer& faceName = {},
  const ItemNamer& pointName = {}, const PlaceNamer& placeName = {}, const ProgressCallback& progress = {});

/// Node positions (arclengths) of `count` segments over [0, length], sizes varying
/// geometrically from startSize to endSize.
std::vector<double> GradedPositions(double length, int count, double startSize, double endSize);

} // namespace ags

#endif
