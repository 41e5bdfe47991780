// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file PatchSplits.h
 * @brief Splits of virtual faces that no map or primitive meshes well, before meshing:
 * at reflex vertices, concave bends, kinks and thin reflex vertices, at a vertex near the
 * folded quads of a face that folds, and round faces into an O-grid; vertices at convex bends.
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
#ifndef ags_PatchSplits_h
#define ags_PatchSplits_h

#include "Geometry.h"

#include <cstddef>
#include <optional>
#include <vector>

namespace ags
{

/// The cycles after splitting, over the input points and those added.
struct PatchSplit
{
  std::vector<Point2> points;                   ///< the input points, then those added
  std::vector<bool> vertexHint;                 ///< per point
  std::vector<std::vector<std::size_t>> cycles; ///< counter-clockwise
  std::vector<std::size_t> origin;              ///< per cycle: the input cycle it is part of
};

/// Splits the cycles at every concave bend that turns by `minimumTurn` degrees or more.
/// A continuation that meets the boundary within `snapDistance` of a vertex ends there
/// (and is not cut where the line to that vertex would meet the boundary elsewhere);
/// otherwise a point is inserted where it meets it, in every cycle along that segment.
PatchSplit SplitConcaveBends(std::vector<Point2> points, std::vector<bool> vertexHint,
  std::vector<std::vector<std::size_t>> cycles, double minimumTurn, double snapDistance);

/// Splits faces at their kinks: vertices where the boundary, straight for `minimumRun` on
/// both sides, turns towards the face by `mildest` to `sharpest` degrees (a map's side
/// bent there, v_notch's tip). Linear interpolation leans every grid line of a map with a
/// bent side; cut along the grid line through the kink, square to one of its runs (the one
/// square to a long straight piece elsewhere in the face, where only one is), the face falls into a
/// block that stays square and one whose lines a parallel side can keep straight.
void SplitAtKinks(PatchSplit& split, double mildest, double sharpest, double minimumRun, double snapDistance);
/// Splits each triangle with a right corner (three corners below `cornerAngle` degrees,
/// one within `rightTolerance` of 90, straight sides, legs at least `minimumLeg` long): from
/// the middle of its long side, square to each leg, into a block at the right corner whose
/// lines run along the legs and two triangles like it, each right-cornered where a cut
/// meets a leg, split again while their legs are long enough. A triangle primitive leans
/// every quad of a right triangle; so split, only the cells at its sharp corners lean.
void SplitRightTriangles(PatchSplit& split, double cornerAngle, double rightTolerance, double minimumLeg,
  double snapDistance);
/// Splits faces across their vertices of 180 to `largestAngle` degrees (the reflex vertices
/// stage 3's splits leave a few degrees past 180) where the face is thinner than
/// `maximumWidth` along the vertex's bisector, but not 20 times thinner (a spike's needle
/// bent at the star's reflex vertex): a node across so thin a strip would have to lie in
/// the vertex's narrow wedge and beyond the cells of the other side at once, and the quads
/// there folded. Cut along the bisector, the strip falls into two needles whose corners are
/// all convex.
void SplitThinReflexVertices(PatchSplit& split, double largestAngle, double maximumWidth);
/// Splits faces at their reflex vertices past `largestAngle` degrees (a partition the user
/// drew, the fuzzer's chords), which no map or primitive meshes without folding: each (a
/// face's sharpest first) is cut by the paper's notch projection, to its foot on a segment of its
/// face or to a point the face's boundary has, whichever eqn (5) ranks first among the
/// straight cuts that stay inside the face and leave at most `resolvedAngle` on both sides
/// (where none does, `largestAngle`; a point within `snapDistance` of the foot takes it).
/// A face that visits a point twice is left as it is.
void SplitReflexVertices(PatchSplit& split, double largestAngle, double resolvedAngle, double snapDistance);
/// Cuts one point (vertex or not) with an interior angle above `smallestAngle` and at most
/// `largestAngle` degrees (those SplitReflexVertices leaves) closer than `reach` to one of
/// the `tangled` points (the nodes of a mesh's folded quads), as SplitReflexVertices cuts a
/// reflex vertex: the `candidate`-th of them, the nearest first. Returns how many such points
/// there were; `factor` is the cut's eqn (5) factor (infinite for the sector's middle),
/// nothing where none was cut.
std::size_t CutReflexCandidate(PatchSplit& split, const std::vector<Point2>& tangled, double reach,
  double smallestAngle, double largestAngle, double resolvedAngle, double snapDistance, std::size_t candidate,
  std::optional<double>& factor);
/// Makes the middle of every convex bend that turns by `minimumTurn` degrees or more a
/// vertex (and of each half of a bend that turns by twice that, and so on): a fillet that
/// stage 1 found mild at the element size is a corner of the face at the mesh's scale,
/// and without a vertex there no map could put a corner in it (a face rounded at two
/// corners had two vertices, and got a corner on a straight side).
void MarkConvexBends(PatchSplit& split, double minimumTurn);

/// Splits each cycle with fewer than three corners (interior angles below
/// `cornerAngle` degrees at its vertices: a disk, an oval, a stadium, a half-disk) into an
/// O-grid: an inner quadrilateral half-way to the boundary and four maps around it, from
/// four boundary points spread evenly by arclength (its corners among them). A face whose
/// inner quadrilateral would leave it is left alone, and so, if `sharpOnes` says so, is one
/// with a corner below `sharpestCorner` degrees (a thin triangle whose third corner is
/// blunt, whose O-grid's maps may fold at its tips). Returns the number of such sharp ones.
enum class SharpRoundFaces
{
  Split,
  Left
};
std::size_t SplitRoundFaces(
  PatchSplit& split, double cornerAngle, double sharpestCorner, SharpRoundFaces sharpOnes);

} // namespace ags

#endif
