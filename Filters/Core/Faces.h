// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file Faces.h
 * @brief Turns raw 3D loops into validated planar faces: outer loop plus holes, each in a
 * local 2D frame, outer loops counter-clockwise and holes clockwise.
 *
 * Loops are grouped into faces by containment (even nesting depth = outer loop, odd = hole
 * of the nearest enclosing outer loop), or by a face id when the caller gives one. Every
 * violation of the input contract throws InputError naming the loop.
 */
#ifndef ags_Faces_h
#define ags_Faces_h

#include "Geometry.h"
#include "InputError.h"
#include "Progress.h"

#include <cstddef>
#include <string>
#include <vector>

namespace ags
{

/// A closed loop as read from the input: the closing point is not repeated.
struct InputLoop
{
  std::vector<Vec3> points;
  long long sourceCell = -1; ///< input cell id, for messages
  long long faceId = -1;     ///< used only when BuildFaces is told to group by face id
  /// The input cell of each segment (point i to i + 1, the last one closing the loop) when
  /// the loop joins several cells (JoinChains); empty when all come from sourceCell.
  std::vector<long long> segmentCells;
  /// The input point id of each point, for carrying the input's point data; empty where
  /// the reader gives none.
  std::vector<long long> pointIds;
  long long SegmentCell(std::size_t segment) const
  {
    return this->segmentCells.empty() ? this->sourceCell : this->segmentCells[segment];
  }
};

/// An open polyline as read from the input: a piece of a loop whose ends do not meet.
struct InputChain
{
  std::vector<Vec3> points;
  long long sourceCell = -1;
  long long faceId = -1;
  std::vector<long long> pointIds; ///< as InputLoop's: one per point, or empty
};

/// Joins open chains end to end into closed loops, where their end points coincide exactly
/// (as the segments of vtkFeatureEdges or a CAD edge list do); the loops keep the chains'
/// point ids when every chain has them (where two chains meet, the id in the one joined
/// first). Throws InputError naming a chain whose end meets no other chain, or where three
/// or more chain ends meet.
std::vector<InputLoop> JoinChains(const std::vector<InputChain>& chains);

/// An orthonormal frame of a face's plane; the face is counter-clockwise around `normal`.
struct PlaneFrame
{
  Vec3 origin;
  Vec3 u{ 1, 0, 0 };
  Vec3 v{ 0, 1, 0 };
  Vec3 normal{ 0, 0, 1 };

  Point2 ToPlane(const Vec3& p) const
  {
    const Vec3 d = p - origin;
    return { Dot(d, u), Dot(d, v) };
  }
  Vec3 ToSpace(const Point2& p) const { return origin + p.x * u + p.y * v; }
};

/// Names places of the plane of `frame` by their (x, y, z) in space.
PlaceNamer PlacesOf(const PlaneFrame& frame);

struct FaceLoop
{
  std::size_t inputLoop = 0;  ///< index into the InputLoop list (the output LoopId)
  bool isHole = false;
  std::vector<Point2> points; ///< outer loops counter-clockwise, holes clockwise
  /// Whether `points` run against the input's point order (from the same first point).
  bool reversed = false;
};

struct Face
{
  long long faceId = 0;        ///< the input FaceId when grouping by id, else 0, 1, 2, ...
  PlaneFrame frame;
  std::vector<FaceLoop> loops; ///< loops[0] is the outer loop
};

/// The checks that loops alone in their plane are simple polygons, left by BuildFaces to
/// its caller when asked: nothing BuildFaces does after them needs them, and on a loop of
/// 10^6 points they take a third of its time, which can then pass beside the marking.
struct SimplicityChecks
{
  struct Loop
  {
    std::string name; ///< for messages (the input loops may be gone when they run)
    PlaneFrame frame;
    std::vector<Point2> points; ///< in the input's order
  };
  std::vector<Loop> pending;

  /// Throws the InputError BuildFaces would have thrown, for the first loop not simple.
  void Run() const;
};

/// Validates the loops and groups them into faces. When `groupByFaceId` is set, each
/// InputLoop::faceId names its face (the largest loop of a face is its outer loop);
/// otherwise faces follow from containment among coplanar loops. The loops are checked and
/// measured on up to `threads` threads (0: one per core); the result does not depend on it.
/// With `deferred`, the simplicity of the loops alone in their plane is not checked but
/// left there (BuildFaces runs them itself before any error of its own that a loop-by-loop
/// pass would have met after them).
std::vector<Face> BuildFaces(const std::vector<InputLoop>& loops, bool groupByFaceId,
  const ProgressCallback& progress = {}, unsigned threads = 1, SimplicityChecks* deferred = nullptr);

/// The frame of one validated loop's plane: the loop runs counter-clockwise around its
/// normal. Throws InputError as BuildFaces does for a bad loop.
PlaneFrame FrameOfLoop(const InputLoop& loop);

/// l_c of eqn (5): the diagonal of the smallest rectangle enclosing the points (CGAL's
/// min_rectangle_2 on their convex hull). It is the 2D bounding box's diagonal in the face's
/// own axes, and does not change when the face is rotated in its plane.
double CharacteristicLength(const std::vector<Point2>& points);
/// The same for the vertices of a simple polygon (a loop stage 1 has checked), in linear
/// time: its convex hull by Melkman's algorithm instead of CGAL's sort (at 10^6 vertices, a
/// fifth of stage 2's set-up).
double CharacteristicLengthOfLoop(const std::vector<Point2>& loop);

/// Twice the signed area of a 2D loop (positive when counter-clockwise).
double TwiceSignedArea(const std::vector<Point2>& points);

} // namespace ags

#endif
