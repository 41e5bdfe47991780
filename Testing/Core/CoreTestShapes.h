// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file CoreTestShapes.h
 * @brief Shapes and helpers for the unit tests of the VTK-free core: 2D outlines built in
 * code, placed into 3D, and small queries on the results of BuildFaces / MarkConcavity.
 */
#ifndef ags_CoreTestShapes_h
#define ags_CoreTestShapes_h

#include "Concavity.h"
#include "Faces.h"
#include "Geometry.h"
#include "Transfinite.h"

#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

namespace agstest
{

using Outline = std::vector<ags::Point2>;

// ---- 2D outlines -------------------------------------------------------------------------

/// Axis-aligned rectangle [x0, x1] x [y0, y1], counter-clockwise from (x0, y0).
Outline Rectangle(double x0, double y0, double x1, double y1);

/// The same outline walked the other way round, keeping the first point first.
Outline Reversed(Outline outline);

/// `samples` points on a circle, counter-clockwise, the first at angle 0.
Outline Circle(ags::Point2 centre, double radius, int samples);

/// Points on a circular arc from `startDegrees` to `endDegrees` (either direction) every
/// `stepDegrees`, both ends included.
Outline Arc(ags::Point2 centre, double radius, double startDegrees, double endDegrees,
  double stepDegrees);

/// Concatenation of outline pieces.
Outline Join(const std::vector<Outline>& pieces);

/// The L (0,0),(60,0),(60,20),(20,20),(20,50),(0,50): one reflex corner at (20,20).
Outline LShape();

/// The T (20,0),(40,0),(40,40),(60,40),(60,60),(0,60),(0,40),(20,40): two reflex corners,
/// (40,40) and (20,40), facing each other across the stem's top.
Outline TShape();

/// The L (0,0),(60,0),(60,20), concave quarter-circle fillet of radius 10 around
/// LFilletCentre() from (30,20) to (20,30) sampled every 10 degrees, then (20,60),(0,60).
Outline LWithFillet();
constexpr ags::Point2 LFilletCentre{ 30.0, 30.0 };
constexpr double LFilletRadius = 10.0;

/// Plate [0,120] x [0,60] with the rectangular slots [20,50] x [15,45] and
/// [70,100] x [20,40], all counter-clockwise: outer loop first, then the two slots.
std::vector<Outline> PlateWithSlots();

// ---- Placement into 3D -------------------------------------------------------------------

/// Maps 2D outline coordinates into space: origin + scale * (x * u + y * v), u and v
/// orthonormal.
struct Placement
{
  ags::Vec3 origin;
  ags::Vec3 u{ 1, 0, 0 };
  ags::Vec3 v{ 0, 1, 0 };
  double scale = 1.0;

  ags::Vec3 Apply(ags::Point2 p) const;
};

/// The identity: the outline lies in the plane z = 0.
Placement InXyPlane();

/// The plane x = `x`, outline (x, y) going to (y, z).
Placement InPlaneX(double x);

/// A rotation by `degrees` about `axis` (any length), then a translation.
Placement Rotated(ags::Vec3 axis, double degrees, ags::Vec3 translation);

/// `placement` with its scale multiplied by `factor` (about the world origin).
Placement Scaled(Placement placement, double factor);

/// A placement with a name, for tests run once per placement.
struct PlacementCase
{
  std::string name;
  Placement placement;
};

/// Lets GoogleTest print the case by its name.
void PrintTo(const PlacementCase& testCase, std::ostream* os);

// ---- Input loops -------------------------------------------------------------------------

ags::InputLoop Loop(const Outline& outline, const Placement& placement = InXyPlane(),
  long long faceId = -1);

std::vector<ags::InputLoop> Loops(const std::vector<Outline>& outlines,
  const Placement& placement = InXyPlane());

/// ConcavityOptions with the given element size and the defaults otherwise.
ags::ConcavityOptions WithElementSize(double elementSize);

/// BuildFaces (by containment) then MarkConcavity at the given element size.
ags::ConcavityResult Mark(const std::vector<ags::InputLoop>& loops, double elementSize);

/// An n x n grid of quads over [0, n]^2, counter-clockwise, nodes row by row; `hole` leaves
/// out the middle quad (n odd).
std::vector<ags::Quad> GridQuads(std::size_t n, bool hole = false);

// ---- Queries on results ------------------------------------------------------------------

std::size_t CountKind(const ags::MarkedLoop& loop, ags::VertexKind kind);
std::size_t CountKind(const ags::ConcavityResult& result, ags::VertexKind kind);

/// The VertexKind of every node of the loop, in loop order.
std::vector<ags::VertexKind> Kinds(const ags::MarkedLoop& loop);

/// The nodes of the given kind in the face.
std::vector<ags::BoundaryNode> NodesOfKind(const ags::MarkedFace& face, ags::VertexKind kind);

/// A node's position back in space.
ags::Vec3 InSpace(const ags::MarkedFace& face, const ags::BoundaryNode& node);

/// The distance between two points of space.
double Distance(ags::Vec3 a, ags::Vec3 b);

/// Readable names for failure messages.
std::string KindName(ags::VertexKind kind);

} // namespace agstest

namespace ags
{
/// Lets GoogleTest print VertexKind values by name (found by argument-dependent lookup).
void PrintTo(VertexKind kind, std::ostream* os);
} // namespace ags

#endif
