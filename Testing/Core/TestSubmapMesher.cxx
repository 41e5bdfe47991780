// SPDX-License-Identifier: GPL-3.0-or-later
// Stage 4's core: corner picking, transfinite interpolation, primitives, interval
// constraints, node alignment along chains of maps, frozen counts, smoothing and its work
// bound, and the sharp turns as vertices (MeshSubmapWithSharpTurns).
#include "CoreTestShapes.h"
#include "PatchSplits.h"
#include "IntervalAssignment.h"
#include "SubmapMesher.h"
#include "SubmapTopology.h"
#include "SubmapVertices.h"
#include "Transfinite.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <map>
#include <numeric>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace
{
using ags::Point2;

double Distance(Point2 a, Point2 b)
{
  return ags::Length(a - b);
}

/// Each cell angle of the mesh, in degrees.
std::vector<double> CellAngles(const ags::SubmapMesh& mesh)
{
  std::vector<double> angles;
  for (const ags::Quad& q : mesh.quads)
  {
    for (std::size_t k = 0; k < 4; ++k)
    {
      const Point2 corner = mesh.nodes[q[k]];
      angles.push_back(ags::CounterClockwiseAngle(
        mesh.nodes[q[(k + 1) % 4]] - corner, mesh.nodes[q[(k + 3) % 4]] - corner));
    }
  }
  return angles;
}

/// Undirected cell edges and how many cells use each.
std::map<std::pair<std::size_t, std::size_t>, int> EdgeUses(const ags::SubmapMesh& mesh)
{
  std::map<std::pair<std::size_t, std::size_t>, int> uses;
  for (const ags::Quad& q : mesh.quads)
  {
    for (std::size_t k = 0; k < 4; ++k)
    {
      const std::size_t a = q[k];
      const std::size_t b = q[(k + 1) % 4];
      ++uses[{ std::min(a, b), std::max(a, b) }];
    }
  }
  return uses;
}

double MeshArea(const ags::SubmapMesh& mesh)
{
  double area = 0.0;
  for (const ags::Quad& q : mesh.quads)
  {
    std::vector<Point2> corners;
    for (std::size_t node : q)
    {
      corners.push_back(mesh.nodes[node]);
    }
    for (std::size_t k = 0; k < 4; ++k)
    {
      area += 0.5 * ags::Cross(corners[k], corners[(k + 1) % 4]);
    }
  }
  return area;
}

/// An L-shape 20 × 20 with the 10 × 10 notch cut away, as stage 3 gives it: two rectangles
/// sharing the split line from the reflex corner (point 3) to its pair vertex (point 6).
struct LShape
{
  std::vector<Point2> points{ { 0, 0 }, { 20, 0 }, { 20, 10 }, { 10, 10 }, { 10, 20 }, { 0, 20 }, { 0, 10 } };
  std::vector<bool> vertices = std::vector<bool>(7, true);
  std::vector<std::vector<std::size_t>> cycles{ { 0, 1, 2, 3, 6 }, { 6, 3, 4, 5 } };
};

/// Between a plate's corner (10, 10) and a quarter of a hole of radius 5 round (0, 0): five
/// right angles (points 0 to 4, the stage's vertices) and a concave arc of 7 points (5 to
/// 11) from (0, 5) round to (5, 0), as one virtual face.
struct QuarterHoleRegion
{
  std::vector<Point2> points{ { 5, 0 }, { 10, 0 }, { 10, 10 }, { 0, 10 }, { 0, 5 } };
  std::vector<bool> vertices;
  std::vector<std::size_t> cycle;

  QuarterHoleRegion()
  {
    for (int k = 7; k >= 1; --k)
    {
      const double angle = ags::Pi / 2.0 * (k / 8.0);
      this->points.push_back({ 5 * std::cos(angle), 5 * std::sin(angle) });
    }
    for (std::size_t k = 0; k < this->points.size(); ++k)
    {
      this->cycle.push_back(k);
      this->vertices.push_back(k < 5);
    }
  }
};

/// Edges along their chains at one size, with frozen counts by (start, end) point: the
/// describer a caller with frozen edges gives MeshSubmap.
ags::EdgeDescriber FrozenAt(const std::vector<Point2>& points, double size,
  const std::map<std::pair<std::size_t, std::size_t>, int>& frozen)
{
  return [&points, size, frozen](const std::vector<std::size_t>& chain, const std::vector<Point2>&, bool) {
    ags::EdgeDescription edge;
    for (std::size_t p : chain)
    {
      edge.curve.push_back(points[p]);
    }
    edge.startSize = edge.endSize = size;
    for (const auto& ends : { std::pair{ chain.front(), chain.back() }, std::pair{ chain.back(), chain.front() } })
    {
      const auto it = frozen.find(ends);
      if (it != frozen.end())
      {
        edge.frozenGroup = static_cast<long long>(std::distance(frozen.begin(), it));
        edge.frozenCount = it->second;
      }
    }
    return edge;
  };
}

namespace
{
/// The sides of a patch with the nodes `xsBottom` along y = 0 and `xsTop` along y = height
/// (both from x = 0 to the same end), and `rows` uniform cells up its straight sides.
std::array<std::vector<std::size_t>, 4> PatchSides(std::vector<Point2>& nodes, const std::vector<double>& xsBottom,
  const std::vector<double>& xsTop, double height, std::size_t rows)
{
  std::array<std::vector<std::size_t>, 4> sides;
  auto add = [&](Point2 p) {
    nodes.push_back(p);
    return nodes.size() - 1;
  };
  for (double x : xsBottom)
  {
    sides[0].push_back(add({ x, 0 }));
  }
  sides[1].push_back(sides[0].back());
  for (std::size_t j = 1; j <= rows; ++j)
  {
    sides[1].push_back(add({ xsTop.back(), height * static_cast<double>(j) / static_cast<double>(rows) }));
  }
  sides[2].push_back(sides[1].back());
  for (std::size_t i = xsTop.size() - 1; i-- > 0;)
  {
    sides[2].push_back(add({ xsTop[i], height }));
  }
  sides[3].push_back(sides[2].back());
  for (std::size_t j = rows; j-- > 1;)
  {
    sides[3].push_back(add({ 0, height * static_cast<double>(j) / static_cast<double>(rows) }));
  }
  sides[3].push_back(sides[0].front());
  return sides;
}
} // namespace

TEST(FillPatch, ARectangleWithAlignedNodesGetsAStraightGrid)
{
  // Bottom nodes graded, top the same; left and right uniform.
  const std::vector<double> xs{ 0, 1, 3, 6, 10 };
  std::vector<Point2> nodes;
  const auto sides = PatchSides(nodes, xs, xs, 4.0, 2);
  std::vector<ags::Quad> quads;
  const ags::FilledPatch filled = ags::FillPatch(sides, nodes, quads, 0.99);
  ASSERT_EQ(quads.size(), 8u);
  ASSERT_EQ(nodes.size() - filled.firstNode, 3u);
  for (std::size_t i = 1; i + 1 < xs.size(); ++i)
  {
    EXPECT_NEAR(nodes[filled.firstNode + i - 1].x, xs[i], 1e-12);
    EXPECT_NEAR(nodes[filled.firstNode + i - 1].y, 2.0, 1e-12);
  }
  EXPECT_NEAR(ags::MinimumScaledJacobian(nodes, quads), 1.0, 1e-12);
  EXPECT_FALSE(filled.anyBelow);
}

TEST(FillPatch, ItsCheckFindsAQuadBelowTheThresholdExactlyWhenThereIsOne)
{
  // The bottom's nodes bunched at its right end and the top's at its left: sheared quads.
  const std::vector<double> bottom{ 0, 7, 8, 9, 10 };
  const std::vector<double> top{ 0, 1, 2, 3, 10 };
  std::vector<Point2> shape;
  const auto shapeSides = PatchSides(shape, bottom, top, 3.0, 3);
  std::vector<ags::Quad> shapeQuads;
  ags::FillPatch(shapeSides, shape, shapeQuads, 0.0);
  const double minimum = ags::MinimumScaledJacobian(shape, shapeQuads);
  ASSERT_GT(minimum, 0.05);
  ASSERT_LT(minimum, 0.95);
  for (double threshold : { -0.5, 0.0, minimum - 0.01, minimum + 0.01, 0.99 })
  {
    std::vector<Point2> nodes;
    const auto sides = PatchSides(nodes, bottom, top, 3.0, 3);
    std::vector<ags::Quad> quads;
    EXPECT_EQ(ags::FillPatch(sides, nodes, quads, threshold).anyBelow, minimum < threshold) << threshold;
  }
}

TEST(PickCorners, RectanglesAreMapsAndTrianglesArePrimitives)
{
  auto typeOf = [](std::vector<Point2> polygon) {
    std::vector<std::size_t> cycle(polygon.size());
    for (std::size_t k = 0; k < cycle.size(); ++k)
    {
      cycle[k] = k;
    }
    ags::SubmapTopology topology =
      ags::BuildSubmapTopology(polygon, std::vector<bool>(polygon.size(), true), { cycle }, 1.0);
    ags::PickCorners(topology);
    return std::make_pair(topology.faces[0].type, topology.faces[0].corners.size());
  };
  EXPECT_EQ(typeOf({ { 0, 0 }, { 4, 0 }, { 4, 1 }, { 0, 1 } }), std::make_pair(ags::PatchType::Map, std::size_t{ 4 }));
  // A rectangle with a point on a side: that point is a side vertex.
  EXPECT_EQ(typeOf({ { 0, 0 }, { 2, 0 }, { 4, 0 }, { 4, 1 }, { 0, 1 } }).second, 4u);
  EXPECT_EQ(typeOf({ { 0, 0 }, { 4, 0 }, { 0, 4 } }), std::make_pair(ags::PatchType::Polygon, std::size_t{ 3 }));
  // A chamfered rectangle (90, 90, 135, 135, 90): a map keeps better angles than a pentagon.
  EXPECT_EQ(typeOf({ { 0, 0 }, { 4, 0 }, { 4, 3 }, { 3, 4 }, { 0, 4 } }).first, ags::PatchType::Map);
}

/// A 4 x 2 rectangle whose lower right corner is rounded by a quarter circle of radius
/// 0.5 in 4 chords, counter-clockwise from (0, 0); only its other corners are vertices.
std::pair<std::vector<Point2>, std::vector<bool>> RoundedAtTheLowerRight()
{
  std::vector<Point2> points{ { 0, 0 } };
  for (int k = 0; k <= 4; ++k)
  {
    const double a = -0.5 * ags::Pi + 0.125 * ags::Pi * k;
    points.push_back(Point2{ 3.5, 0.5 } + 0.5 * Point2{ std::cos(a), std::sin(a) });
  }
  points.push_back({ 4, 2 });
  points.push_back({ 0, 2 });
  std::vector<bool> vertex(points.size(), false);
  vertex[0] = vertex[6] = vertex[7] = true;
  return { points, vertex };
}

TEST(MarkConvexBends, AFilletTurningARightAngleGetsAVertexAtItsMiddle)
{
  const auto [points, vertex] = RoundedAtTheLowerRight();
  ags::PatchSplit split{ points, vertex, { std::vector<std::size_t>(points.size()) }, { 0 } };
  std::iota(split.cycles[0].begin(), split.cycles[0].end(), std::size_t{ 0 });
  ags::MarkConvexBends(split, 60.0);
  // The arc's middle: the third of its five points.
  std::vector<bool> expected = vertex;
  expected[3] = true;
  EXPECT_EQ(split.vertexHint, expected);
  // Below the turn asked for, nothing.
  ags::PatchSplit unchanged{ points, vertex, split.cycles, { 0 } };
  ags::MarkConvexBends(unchanged, 100.0);
  EXPECT_EQ(unchanged.vertexHint, vertex);
}

/// One face whose points are all vertices, counter-clockwise.
struct VertexCycle
{
  explicit VertexCycle(std::vector<Point2> corners)
    : points(std::move(corners))
    , vertices(points.size(), true)
    , cycle(points.size())
  {
    std::iota(cycle.begin(), cycle.end(), std::size_t{ 0 });
  }
  std::vector<Point2> points;
  std::vector<bool> vertices;
  std::vector<std::size_t> cycle;
};

/// v_notch's left half: a rectangle 40 x 25 under a trapezoid whose right side slants from
/// the notch's tip (40, 25) to (30, 50): one face, its right side bent at the tip by 21.8
/// degrees.
struct BentSideFace : VertexCycle
{
  BentSideFace()
    : VertexCycle({ { 0, 0 }, { 40, 0 }, { 40, 25 }, { 30, 50 }, { 0, 50 } })
  {
  }
};

/// The face meshed at the element size, with the mesher's defaults otherwise.
ags::SubmapMesh MeshOf(const VertexCycle& face, double elementSize)
{
  ags::SubmapOptions options;
  options.elementSize = elementSize;
  return ags::MeshSubmap(face.points, face.vertices, { face.cycle }, options);
}

/// How far a quad's corner angles stray from 90 degrees, at most.
double WorstRightAngleDeviation(const ags::SubmapMesh& mesh, const ags::Quad& q)
{
  double worst = 0.0;
  for (std::size_t k = 0; k < 4; ++k)
  {
    const Point2 corner = mesh.nodes[q[k]];
    const double angle =
      ags::CounterClockwiseAngle(mesh.nodes[q[(k + 1) % 4]] - corner, mesh.nodes[q[(k + 3) % 4]] - corner);
    worst = std::max(worst, std::fabs(angle - 90.0));
  }
  return worst;
}

TEST(SplitAtKinks, ABentSideIsCutSquareToTheRunThatIsSquareToTheFace)
{
  const BentSideFace face;
  ags::PatchSplit split{ face.points, face.vertices, { face.cycle }, { 0 } };
  ags::SplitAtKinks(split, 12.0, 35.0, 5.0, 1.5);
  // Square to the tip's vertical run (square to the bottom and top), not to the slanted one.
  ASSERT_EQ(split.cycles.size(), 2u);
  ASSERT_EQ(split.points.size(), 6u);
  EXPECT_NEAR(Distance(split.points[5], { 0, 25 }), 0.0, 1e-12);
  EXPECT_TRUE(split.vertexHint[5]);
  EXPECT_EQ(split.origin, (std::vector<std::size_t>{ 0, 0 }));
  // Milder than the kinks asked for: no cut.
  ags::PatchSplit mild{ face.points, face.vertices, { face.cycle }, { 0 } };
  ags::SplitAtKinks(mild, 25.0, 35.0, 5.0, 1.5);
  EXPECT_EQ(mild.cycles.size(), 1u);
}

TEST(SplitAtKinks, ACutThatWouldEndOnAnotherFaceIsNotMade)
{
  // The same face with a neighbour across its left side: a cut to (0, 25) would give the
  // neighbour a vertex, and its counts to the maps beside it.
  BentSideFace face;
  face.points.push_back({ -10, 0 });
  face.points.push_back({ -10, 50 });
  face.vertices.resize(7, true);
  ags::PatchSplit split{ face.points, face.vertices, { face.cycle, { 5, 0, 4, 6 } }, { 0, 1 } };
  ags::SplitAtKinks(split, 12.0, 35.0, 5.0, 1.5);
  EXPECT_EQ(split.cycles.size(), 2u);
  EXPECT_EQ(split.points.size(), 7u);
}

/// A star's spike bent at the star's reflex vertex (star:0:0:3150 of the property test, its
/// virtual face between two split lines, from the reflex vertex's right): tips of 1.1 and
/// 1.9 degrees at the ends, the reflex vertex of 184.1 degrees on one side and a vertex of
/// 172.9 on the other, 0.17 apart across the bend.
struct BentNeedle
{
  std::vector<Point2> points{ { 3.307196, 3.832069 }, { 9.672415, 10.219355 }, { 3.199582, 3.964944 },
    { 1.556561, 1.928900 }, { 0.0, 0.0 }, { 1.605069, 1.859804 } };
  std::vector<bool> vertices = std::vector<bool>(6, true);
  std::vector<std::size_t> cycle{ 0, 1, 2, 3, 4, 5 };
};

TEST(SplitThinReflexVertices, ABentNeedleIsCutAcrossAtItsReflexVertex)
{
  const BentNeedle needle;
  ags::PatchSplit split{ needle.points, needle.vertices, { needle.cycle }, { 0 } };
  ags::SplitThinReflexVertices(split, 190.0, 0.5);
  // From the reflex vertex to the vertex across, 0.17 away: within a third of the width of
  // the bisector's end, the cut snaps to it.
  ASSERT_EQ(split.cycles.size(), 2u);
  EXPECT_EQ(split.points.size(), 6u);
  for (const auto& cycle : split.cycles)
  {
    EXPECT_NE(std::find(cycle.begin(), cycle.end(), 0), cycle.end());
    EXPECT_NE(std::find(cycle.begin(), cycle.end(), 2), cycle.end());
  }
  // Wider than asked for, 20 times thinner, or past the angles asked for: no cut.
  for (const auto& [largest, width] : { std::pair(190.0, 0.1), std::pair(190.0, 4.0), std::pair(184.0, 0.5) })
  {
    ags::PatchSplit uncut{ needle.points, needle.vertices, { needle.cycle }, { 0 } };
    ags::SplitThinReflexVertices(uncut, largest, width);
    EXPECT_EQ(uncut.cycles.size(), 1u);
  }
}

/// The largest interior angle of the cycle, in degrees.
double LargestAngle(const std::vector<Point2>& points, const std::vector<std::size_t>& cycle)
{
  double largest = 0.0;
  for (std::size_t i = 0; i < cycle.size(); ++i)
  {
    const Point2 here = points[cycle[i]];
    largest = std::max(largest, ags::CounterClockwiseAngle(points[cycle[(i + 1) % cycle.size()]] - here,
                                  points[cycle[(i + cycle.size() - 1) % cycle.size()]] - here));
  }
  return largest;
}

/// An L of four by four, its arm one wide below and two wide on the left: the reflex vertex
/// (2, 1) is nearer the bottom than the left side.
struct LFace
{
  std::vector<Point2> points{ { 0.0, 0.0 }, { 4.0, 0.0 }, { 4.0, 1.0 }, { 2.0, 1.0 }, { 2.0, 4.0 },
    { 0.0, 4.0 } };
  std::vector<bool> vertices = std::vector<bool>(6, true);
  std::vector<std::size_t> cycle{ 0, 1, 2, 3, 4, 5 };
};

TEST(SplitReflexVertices, AReflexVertexIsCutByItsShortestNotchProjection)
{
  const LFace l;
  ags::PatchSplit split{ l.points, l.vertices, { l.cycle }, { 0 } };
  ags::SplitReflexVertices(split, 230.0, 185.0, 0.3);
  // Square down to the bottom (1 long; square to the left side, 2): a new vertex at its foot,
  // and two rectangles, the reflex vertex on the left one's side.
  ASSERT_EQ(split.cycles.size(), 2u);
  ASSERT_EQ(split.points.size(), 7u);
  EXPECT_EQ(split.points[6].x, 2.0);
  EXPECT_EQ(split.points[6].y, 0.0);
  EXPECT_TRUE(split.vertexHint[6]);
  EXPECT_EQ(split.cycles[0], (std::vector<std::size_t>{ 3, 4, 5, 0, 6 }));
  EXPECT_EQ(split.cycles[1], (std::vector<std::size_t>{ 6, 1, 2, 3 }));
  EXPECT_NEAR(LargestAngle(split.points, split.cycles[0]), 180.0, 1e-9);
  EXPECT_NEAR(LargestAngle(split.points, split.cycles[1]), 90.0, 1e-9);
  // Past the angles asked for: no cut.
  ags::PatchSplit uncut{ l.points, l.vertices, { l.cycle }, { 0 } };
  ags::SplitReflexVertices(uncut, 270.0, 185.0, 0.3);
  EXPECT_EQ(uncut.cycles.size(), 1u);
}

TEST(SplitReflexVertices, APointNearTheFootTakesTheCutAndAFootOnASharedSegmentIsTheNeighboursVertex)
{
  // A point of the bottom 0.1 from the foot takes the cut (no sliver beside it).
  LFace l;
  l.points.push_back({ 1.9, 0.0 });
  l.vertices.push_back(false);
  l.cycle.insert(l.cycle.begin() + 1, 6);
  ags::PatchSplit snapped{ l.points, l.vertices, { l.cycle }, { 0 } };
  ags::SplitReflexVertices(snapped, 230.0, 185.0, 0.3);
  ASSERT_EQ(snapped.cycles.size(), 2u);
  EXPECT_EQ(snapped.points.size(), 7u);
  EXPECT_TRUE(snapped.vertexHint[6]);
  // With a face below sharing the bottom, the foot goes into its cycle too.
  const LFace plain;
  const std::vector<Point2> points = [&] {
    std::vector<Point2> all = plain.points;
    all.insert(all.end(), { { 0.0, -1.0 }, { 4.0, -1.0 } });
    return all;
  }();
  ags::PatchSplit shared{ points, std::vector<bool>(8, true), { plain.cycle, { 6, 7, 1, 0 } }, { 0, 1 } };
  ags::SplitReflexVertices(shared, 230.0, 185.0, 0.3);
  ASSERT_EQ(shared.cycles.size(), 3u);
  ASSERT_EQ(shared.points.size(), 9u);
  EXPECT_EQ(shared.cycles[1], (std::vector<std::size_t>{ 6, 7, 1, 8, 0 }));
}

TEST(SplitReflexVertices, AFaceWalkingABridgeBothWaysIsLeftForTheMesherToRefuse)
{
  // A square around a square hole, joined by a bridge from corner to corner: the hole's
  // corners are of 270 degrees, but the face is no simple polygon.
  const std::vector<Point2> points{ { 0, 0 }, { 4, 0 }, { 4, 4 }, { 0, 4 }, { 1, 1 }, { 1, 3 }, { 3, 3 },
    { 3, 1 } };
  ags::PatchSplit split{ points, std::vector<bool>(8, true), { { 0, 1, 2, 3, 0, 4, 5, 6, 7, 4 } }, { 0 } };
  ags::SplitReflexVertices(split, 230.0, 185.0, 0.3);
  EXPECT_EQ(split.cycles.size(), 1u);
  EXPECT_EQ(split.points.size(), 8u);
}

TEST(MeshSubmap, AConcaveFaceGivenAsOneVirtualFaceHasNoFlatOrInvertedQuad)
{
  // The fuzzer's face (its chords none), every point a vertex: a block with a notch cut
  // down from its top, a fillet at the notch's right bottom corner, reflex vertices of 270
  // and 225 degrees. Mapped whole on four corners, it folded.
  const std::vector<Point2> points{ { 0, 0 }, { 255, 0 }, { 255, 64 }, { 212, 106 }, { 212, 170 },
    { 149, 170 }, { 149, 106 }, { 148, 101 }, { 146, 96 }, { 143, 91 }, { 138, 88 }, { 133, 86 }, { 128, 85 },
    { 64, 85 }, { 64, 170 }, { 0, 170 } };
  std::vector<std::size_t> cycle(points.size());
  std::iota(cycle.begin(), cycle.end(), std::size_t{ 0 });
  ags::SubmapOptions options;
  options.elementSize = 8.5;
  const ags::SubmapMesh mesh =
    ags::MeshSubmap(points, std::vector<bool>(points.size(), true), { cycle }, options);
  EXPECT_GT(mesh.quads.size(), 0u);
  EXPECT_EQ(ags::FlatOrInvertedQuads(mesh.nodes, mesh.quads, 0, mesh.quads.size()), 0u);
}

/// Meshes one face given as one virtual face, `corners` its vertices, and counts its flat
/// and inverted quads.
std::size_t FlatOrInvertedQuadsOfOneFace(
  const std::vector<Point2>& points, const std::vector<bool>& corners, double elementSize)
{
  std::vector<std::size_t> cycle(points.size());
  std::iota(cycle.begin(), cycle.end(), std::size_t{ 0 });
  ags::SubmapOptions options;
  options.elementSize = elementSize;
  const ags::SubmapMesh mesh = ags::MeshSubmap(points, corners, { cycle }, options);
  EXPECT_GT(mesh.quads.size(), 0u);
  return ags::FlatOrInvertedQuads(mesh.nodes, mesh.quads, 0, mesh.quads.size());
}

TEST(CutReflexCandidate, CutsThePointsNearTheFoldedQuadsInTurn)
{
  // A thin dart (the fuzzer's chord_thin_dart_197_degrees): one point of 197.3 degrees, a
  // candidate whether a vertex or not, where a folded quad's node lies near it; past the
  // candidates, nothing is cut.
  const std::vector<Point2> points{ { 0, 179 }, { 39, 116 }, { 69, 0 }, { 116, 0 } };
  ags::PatchSplit split{ points, { true, false, true, true }, { { 0, 1, 2, 3 } }, { 0 } };
  std::optional<double> factor;
  EXPECT_EQ(ags::CutReflexCandidate(split, { { 30, 100 } }, 3.0, 190.0, 230.0, 185.0, 0.45, 0, factor), 0u);
  EXPECT_FALSE(factor);
  const std::vector<Point2> tangled{ { 38, 115 }, { 40, 118 } };
  EXPECT_EQ(ags::CutReflexCandidate(split, tangled, 3.0, 190.0, 230.0, 185.0, 0.45, 1, factor), 1u);
  EXPECT_FALSE(factor);
  EXPECT_EQ(split.cycles.size(), 1u);
  EXPECT_EQ(ags::CutReflexCandidate(split, tangled, 3.0, 190.0, 230.0, 185.0, 0.45, 0, factor), 1u);
  ASSERT_TRUE(factor);
  EXPECT_TRUE(std::isfinite(*factor));
  ASSERT_EQ(split.cycles.size(), 2u);
  EXPECT_TRUE(split.vertexHint[1]); // the cut's start is a vertex now
  for (const std::vector<std::size_t>& cycle : split.cycles)
  {
    EXPECT_NE(std::find(cycle.begin(), cycle.end(), std::size_t{ 1 }), cycle.end());
  }
  // Both parts convex at the cut's start: it is no candidate any more.
  EXPECT_EQ(ags::CutReflexCandidate(split, tangled, 3.0, 190.0, 230.0, 185.0, 0.45, 0, factor), 0u);
}

TEST(MeshSubmap, AFaceThatFoldsAtAVertexOf190To230DegreesIsCutThere)
{
  // The fuzzer's Known/ reproducers, each one virtual face whose vertex of 190-230 degrees
  // no split took: a thin dart (197.3 degrees, 1.8 from the side across, at ElementSize 1.5;
  // 4 quads folded), a sliver 2 across (193.6 degrees, at 16.75; 2) and a dart whose
  // 202-degree point is no vertex (it turns by 22 degrees, less than the FeatureAngle), a
  // side of a triangle primitive (at 1; 64). Meshed again with the cut there, none folds.
  EXPECT_EQ(FlatOrInvertedQuadsOfOneFace(
              { { 0, 179 }, { 39, 116 }, { 69, 0 }, { 116, 0 } }, { true, true, true, true }, 1.5),
    0u);
  EXPECT_EQ(FlatOrInvertedQuadsOfOneFace(
              { { 0, 40 }, { 123, 39 }, { 127, 38 }, { 132, 39 } }, { true, true, true, true }, 16.75),
    0u);
  EXPECT_EQ(FlatOrInvertedQuadsOfOneFace(
              { { 255, 85 }, { 28, 255 }, { 85, 212 }, { 212, 0 } }, { true, true, false, true }, 1.0),
    0u);
}

TEST(SplitRoundFaces, AThinTriangleIsNoRoundFace)
{
  // Corners of 5.2, 11.1 and 163.7 degrees, its sides in points a unit apart: two corners
  // below 150 degrees, as an oval has, but sharp ones.
  std::vector<Point2> points;
  const std::array<Point2, 3> corners{ Point2{ 0.0, 0.0 }, Point2{ 8.0, 0.0 }, Point2{ 5.0, 0.45 } };
  const std::array<int, 3> steps{ 8, 3, 5 };
  for (std::size_t j = 0; j < 3; ++j)
  {
    for (int i = 0; i < steps[j]; ++i)
    {
      const Point2 along = corners[(j + 1) % 3] - corners[j];
      points.push_back(corners[j] + (static_cast<double>(i) / steps[j]) * along);
    }
  }
  std::vector<bool> vertices(points.size(), false);
  vertices[0] = vertices[8] = vertices[11] = true;
  std::vector<std::size_t> cycle(points.size());
  std::iota(cycle.begin(), cycle.end(), std::size_t{ 0 });
  ags::PatchSplit split{ points, vertices, { cycle }, { 0 } };
  EXPECT_EQ(ags::SplitRoundFaces(split, 150.0, 45.0, ags::SharpRoundFaces::Left), 1u);
  EXPECT_EQ(split.cycles.size(), 1u);
  // Its corners above the sharpest asked for, an O-grid: the inner quadrilateral and four maps.
  EXPECT_EQ(ags::SplitRoundFaces(split, 150.0, 4.0, ags::SharpRoundFaces::Left), 0u);
  EXPECT_EQ(split.cycles.size(), 5u);
}

TEST(MeshSubmap, ABentNeedleHasNoFlatOrInvertedQuad)
{
  // As one face, no node across the bend lies both in the reflex vertex's wedge of 4.1
  // degrees and beyond the cells of the other side.
  const BentNeedle needle;
  ags::SubmapOptions options;
  options.elementSize = 0.5;
  const ags::SubmapMesh mesh = ags::MeshSubmap(needle.points, needle.vertices, { needle.cycle }, options);
  EXPECT_EQ(ags::FlatOrInvertedQuads(mesh.nodes, mesh.quads, 0, mesh.quads.size()), 0u);
}

TEST(MeshSubmap, AMapWithABentSideKeepsItsGridLinesStraightAwayFromTheSlant)
{
  const ags::SubmapMesh mesh = MeshOf(BentSideFace(), 5.0);
  // Interpolated as one map, every column leaned (v_notch: 58 % of its quads within 5
  // degrees of square). Cut at the tip, the block below is square, and the trapezoid's
  // top follows the cut's nodes straight up except beside the slant.
  std::size_t square = 0;
  std::size_t below = 0;
  for (const ags::Quad& q : mesh.quads)
  {
    const double worst = WorstRightAngleDeviation(mesh, q);
    const bool isBelow =
      std::all_of(q.begin(), q.end(), [&](auto n) { return mesh.nodes[n].y <= 25.0 + 1e-9; });
    square += worst <= 5.0 ? 1 : 0;
    if (isBelow)
    {
      ++below;
      EXPECT_LT(worst, 1e-9);
    }
  }
  EXPECT_EQ(below, 8u * 5u);
  EXPECT_GE(static_cast<double>(square), 0.75 * static_cast<double>(mesh.quads.size()));
  EXPECT_GT(ags::MinimumScaledJacobian(mesh.nodes, mesh.quads), 0.9);
}

/// The head of the bundled arrow: a right isosceles triangle with its right corner at
/// (90, 30) and its long side on x = 60, where the shaft meets it from y = 15 to 45.
struct ArrowHead : VertexCycle
{
  ArrowHead()
    : VertexCycle({ { 60, 0 }, { 90, 30 }, { 60, 60 }, { 60, 45 }, { 60, 15 } })
  {
  }
};

TEST(SplitRightTriangles, ARightTriangleFallsIntoABlockAtItsRightCornerAndTwoLikeIt)
{
  const ArrowHead head;
  ags::PatchSplit split{ head.points, head.vertices, { head.cycle }, { 0 } };
  // Legs of 42.4: split once at 30 (the halves' legs of 21.2 are too short to split again).
  ags::SplitRightTriangles(split, 150.0, 10.0, 30.0, 1.5);
  ASSERT_EQ(split.cycles.size(), 3u);
  ASSERT_EQ(split.points.size(), 8u); // the long side's middle, and the feet on the legs
  EXPECT_NEAR(Distance(split.points[5], { 60, 30 }), 0.0, 1e-12);
  EXPECT_NEAR(Distance(split.points[6], { 75, 45 }), 0.0, 1e-12);
  EXPECT_NEAR(Distance(split.points[7], { 75, 15 }), 0.0, 1e-12);
  std::vector<std::size_t> sizes;
  for (const auto& cycle : split.cycles)
  {
    sizes.push_back(cycle.size());
  }
  std::sort(sizes.begin(), sizes.end());
  EXPECT_EQ(sizes, (std::vector<std::size_t>{ 4, 4, 4 })); // the block; each triangle with a side vertex
  EXPECT_EQ(split.origin, (std::vector<std::size_t>{ 0, 0, 0 }));
  // Shorter legs than asked for, or no right corner: no cut.
  ags::PatchSplit shortLegs{ head.points, head.vertices, { head.cycle }, { 0 } };
  ags::SplitRightTriangles(shortLegs, 150.0, 10.0, 50.0, 1.5);
  EXPECT_EQ(shortLegs.cycles.size(), 1u);
  const VertexCycle sharp({ { 60, 0 }, { 110, 30 }, { 60, 60 } });
  ags::PatchSplit acute{ sharp.points, sharp.vertices, { sharp.cycle }, { 0 } };
  ags::SplitRightTriangles(acute, 150.0, 10.0, 5.0, 1.5);
  EXPECT_EQ(acute.cycles.size(), 1u);
}

TEST(MeshSubmap, ARightTriangleIsSquareButAtItsSharpCorners)
{
  const ags::SubmapMesh mesh = MeshOf(ArrowHead(), 5.0);
  // As one triangle primitive, no quad was within 5 degrees of square; now the block at the
  // right corner, half the area, is: 16 of the mesh's quads.
  const auto square = static_cast<std::size_t>(std::count_if(mesh.quads.begin(), mesh.quads.end(),
    [&](const ags::Quad& q) { return WorstRightAngleDeviation(mesh, q) <= 5.0; }));
  EXPECT_GE(square, 16u);
  EXPECT_GE(static_cast<double>(square), 0.35 * static_cast<double>(mesh.quads.size()));
  EXPECT_GT(ags::MinimumScaledJacobian(mesh.nodes, mesh.quads), 0.5);
}

/// Whether two segments of the cycle that share no point meet.
bool CrossesItself(const std::vector<Point2>& points, const std::vector<std::size_t>& cycle)
{
  const std::size_t n = cycle.size();
  auto side = [&](std::size_t a, std::size_t b, std::size_t c) {
    return ags::Cross(points[b] - points[a], points[c] - points[a]);
  };
  for (std::size_t i = 0; i < n; ++i)
  {
    for (std::size_t j = i + 1; j < n; ++j)
    {
      const std::size_t a = cycle[i], b = cycle[(i + 1) % n], c = cycle[j], d = cycle[(j + 1) % n];
      if (a == c || a == d || b == c || b == d)
      {
        continue;
      }
      if (side(a, b, c) * side(a, b, d) <= 0.0 && side(c, d, a) * side(c, d, b) <= 0.0)
      {
        return true;
      }
    }
  }
  return false;
}

TEST(SplitConcaveBends, ACutWhoseSnappedEndWouldLeaveTheFaceIsNotMade)
{
  // A fillet (points 3 to 6) turning from leftwards to up by some 90 degrees. The ray from
  // its middle (4) along its entering chord runs left, 0.04 down per unit, just below the
  // straight piece from 10 to 11, and meets the left side 0.05 below the corner 11: within
  // the snap distance (0.3), but the line to that corner passes above point 10 and crosses
  // the boundary between 9 and 10 (a filleted face with holes of the property test,
  // arcs:1:1:15009 of seed 1, folded so). The ray down is cut; the one left is not.
  const std::vector<Point2> points{ { 0, 0 }, { 12, 0 }, { 12, 4 }, { 11.5, 3.98 }, { 11.2, 4.1 }, { 11.05, 4.4 },
    { 11, 4.8 }, { 11, 5.5 }, { 11, 7 }, { 1.3, 3.952 }, { 1, 3.702 }, { 0, 3.702 } };
  std::vector<bool> vertex(points.size(), false);
  vertex[0] = vertex[1] = vertex[2] = vertex[8] = vertex[9] = vertex[11] = true;
  std::vector<std::size_t> cycle(points.size());
  std::iota(cycle.begin(), cycle.end(), std::size_t{ 0 });
  const ags::PatchSplit split = ags::SplitConcaveBends(points, vertex, { cycle }, 60.0, 0.3);
  ASSERT_EQ(split.cycles.size(), 2u);
  for (const std::vector<std::size_t>& part : split.cycles)
  {
    EXPECT_FALSE(CrossesItself(split.points, part));
  }
  EXPECT_TRUE(split.vertexHint[4]);
}

TEST(SplitConcaveBends, ACutEndsAtTheNearestVertexWhoseLineStaysInTheFace)
{
  // The face above with a plain point (12) and a vertex (13) 0.1 and 0.2 below the hit on
  // the left side: the corner 11, nearest, would take the line across the boundary, and the
  // segment the ray met ends at a plain point; vertex 13 takes it (a hole's vertex just
  // past the segment the ray met did so on the property test's arcs:1:1:9481).
  std::vector<Point2> points{ { 0, 0 }, { 12, 0 }, { 12, 4 }, { 11.5, 3.98 }, { 11.2, 4.1 }, { 11.05, 4.4 },
    { 11, 4.8 }, { 11, 5.5 }, { 11, 7 }, { 1.3, 3.952 }, { 1, 3.702 }, { 0, 3.702 }, { 0, 3.55 }, { 0, 3.45 } };
  std::vector<bool> vertex(points.size(), false);
  vertex[0] = vertex[1] = vertex[2] = vertex[8] = vertex[9] = vertex[11] = vertex[13] = true;
  std::vector<std::size_t> cycle(points.size());
  std::iota(cycle.begin(), cycle.end(), std::size_t{ 0 });
  const ags::PatchSplit split = ags::SplitConcaveBends(points, vertex, { cycle }, 60.0, 0.3);
  ASSERT_EQ(split.cycles.size(), 3u);
  std::size_t withTheLine = 0;
  for (const std::vector<std::size_t>& part : split.cycles)
  {
    EXPECT_FALSE(CrossesItself(split.points, part));
    const auto at = std::find(part.begin(), part.end(), std::size_t{ 4 });
    withTheLine += at != part.end() && (*(at + 1 == part.end() ? part.begin() : at + 1) == 13 ||
                                         *(at == part.begin() ? part.end() - 1 : at - 1) == 13);
  }
  EXPECT_EQ(withTheLine, 2u);
}

TEST(BuildSubmapTopology, MeasuresAnglesAtTheMeshScale)
{
  auto [points, vertex] = RoundedAtTheLowerRight();
  vertex[3] = true;
  std::vector<std::size_t> cycle(points.size());
  std::iota(cycle.begin(), cycle.end(), std::size_t{ 0 });
  auto angleAtTheFillet = [&](double scale) {
    const ags::SubmapTopology topology = ags::BuildSubmapTopology(points, vertex, { cycle }, scale);
    const ags::TopologyFace& face = topology.faces[0];
    for (std::size_t i = 0; i < face.uses.size(); ++i)
    {
      if (ags::PointsOfUse(topology, face.uses[i]).front() == 3)
      {
        return face.angles[i];
      }
    }
    return -1.0;
  };
  // Between its chords, 157.5 degrees; to the cells of a mesh coarser than the fillet,
  // whose first nodes lie past it on the straight sides, nearly a right angle.
  EXPECT_NEAR(angleAtTheFillet(1e-3), 157.5, 1e-9);
  EXPECT_LT(angleAtTheFillet(1.0), 120.0);
  // PickCorners then makes the rounded rectangle a map with its corners in the fillets.
  ags::SubmapTopology topology = ags::BuildSubmapTopology(points, vertex, { cycle }, 1.0);
  ags::PickCorners(topology);
  EXPECT_EQ(topology.faces[0].type, ags::PatchType::Map);
  EXPECT_EQ(topology.faces[0].corners.size(), 4u);
}

TEST(BuildSubmapTopology, AVertexTheBoundaryRunsStraightThroughIsNoCorner)
{
  // Vertex 1 lies on a straight piece of the boundary; 0.1 on, the boundary bends by 14
  // degrees. At the mesh's scale the vertex turns by as much, but a node 0.1 along or less
  // lies on the straight piece: a corner there would make its quad flat.
  const std::vector<Point2> points{
    { 0, 0 }, { 2, 0 }, { 2.1, 0 }, { 2.5, 0.1 }, { 4, 0.5 }, { 4, 3 }, { 0, 3 } };
  std::vector<bool> vertex(points.size(), true);
  vertex[2] = vertex[3] = false;
  const ags::SubmapTopology topology =
    ags::BuildSubmapTopology(points, vertex, { { 0, 1, 2, 3, 4, 5, 6 } }, 1.0);
  const ags::TopologyFace& face = topology.faces[0];
  ASSERT_EQ(face.uses.size(), 5u);
  EXPECT_EQ(ags::PointsOfUse(topology, face.uses[1]).front(), 1u);
  EXPECT_EQ(face.angles[1], 180.0);
  // Where the boundary turns at the vertex itself, the mesh's scale still measures it
  // (towards the point an element size back, not the one before it).
  EXPECT_NEAR(face.angles[2], 90.0 + ags::Degrees(std::atan2(0.4, 1.5)), 1e-9);
}

TEST(MeshSubmap, AnLShapeGetsStraightRightAnglesAndConformingCells)
{
  const LShape shape;
  ags::SubmapOptions options;
  options.elementSize = 2.5;
  const ags::SubmapMesh mesh = ags::MeshSubmap(shape.points, shape.vertices, shape.cycles, options);
  EXPECT_EQ(mesh.quads.size(), 8u * 4u + 4u * 4u);
  for (double angle : CellAngles(mesh))
  {
    EXPECT_NEAR(angle, 90.0, 1e-9);
  }
  std::size_t boundaryEdges = 0;
  for (const auto& [edge, uses] : EdgeUses(mesh))
  {
    EXPECT_LE(uses, 2);
    boundaryEdges += uses == 1 ? 1 : 0;
  }
  EXPECT_EQ(boundaryEdges, 32u); // perimeter 80 at 2.5
  EXPECT_NEAR(MeshArea(mesh), 300.0, 1e-9);
  for (std::size_t p = 0; p < shape.points.size(); ++p)
  {
    EXPECT_NE(std::find(mesh.vertexSource.begin(), mesh.vertexSource.end(), static_cast<long long>(p)),
      mesh.vertexSource.end());
  }
}

TEST(MeshSubmap, NodesOnAChainOfMapsLineUpWithAVertexAcrossIt)
{
  // A 10 × 4 rectangle over a 10 × 4 rectangle whose top is cut at x = 6.3 by a vertex:
  // the grid line from that vertex must run straight down through the lower block.
  const std::vector<Point2> points{ { 0, 0 }, { 10, 0 }, { 10, 4 }, { 6.3, 4 }, { 0, 4 }, { 10, 8 }, { 0, 8 } };
  std::vector<bool> vertices(points.size(), true);
  const std::vector<std::vector<std::size_t>> cycles{ { 0, 1, 2, 3, 4 }, { 4, 3, 2, 5, 6 } };
  ags::SubmapOptions options;
  options.elementSize = 1.0;
  const ags::SubmapMesh mesh = ags::MeshSubmap(points, vertices, cycles, options);
  for (double angle : CellAngles(mesh))
  {
    EXPECT_NEAR(angle, 90.0, 1e-9);
  }
  bool lineBelow = false;
  for (const Point2& node : mesh.nodes)
  {
    lineBelow = lineBelow || (std::fabs(node.x - 6.3) < 1e-12 && node.y == 0.0);
  }
  EXPECT_TRUE(lineBelow);
}

namespace
{
/// A row of `squares` unit squares from x = 6 on, and at its left end the thin quadrilateral
/// (0, 0), (6, 0), (6, 1), (5, 1) (corners of 11.3, 90, 90 and 168.7 degrees: a triangle
/// primitive, its 168.7-degree vertex a side) as face 0: one chain of maps with it.
ags::SubmapMesh RowWithAThinQuadAtItsEnd(std::size_t squares)
{
  std::vector<Point2> points{ { 0, 0 }, { 5, 1 } };
  for (std::size_t i = 0; i <= squares; ++i)
  {
    points.push_back({ 6.0 + static_cast<double>(i), 0.0 }); // 2 + 2i
    points.push_back({ 6.0 + static_cast<double>(i), 1.0 }); // 3 + 2i
  }
  std::vector<std::vector<std::size_t>> cycles{ { 0, 2, 3, 1 } };
  for (std::size_t i = 0; i < squares; ++i)
  {
    cycles.push_back({ 2 + 2 * i, 4 + 2 * i, 5 + 2 * i, 3 + 2 * i });
  }
  ags::SubmapOptions options;
  options.elementSize = 1.0;
  return ags::MeshSubmap(points, std::vector<bool>(points.size(), true), cycles, options);
}
} // namespace

TEST(MeshSubmap, APrimitiveInAChainTooLargeForTheMilpBecomesAMap)
{
  // A short row keeps the thin quad a triangle primitive, its counts solved by GLPK.
  EXPECT_EQ(RowWithAThinQuadAtItsEnd(10).faceTypes[0], ags::PatchType::Polygon);
  // Past MaxMilpVariables counts GLPK's simplex alone would take minutes (a 10^6-vertex
  // skyline's component did, with seven such quads): the quad becomes a map, and the
  // counts a network that the flow solves.
  const ags::SubmapMesh mesh = RowWithAThinQuadAtItsEnd(ags::MaxMilpVariables);
  EXPECT_EQ(mesh.faceTypes[0], ags::PatchType::Map);
  EXPECT_EQ(ags::FlatOrInvertedQuads(mesh.nodes, mesh.quads, 0, mesh.quads.size()), 0u);
}

TEST(MeshSubmap, ATriangleIsThreeQuadsAroundACentre)
{
  const std::vector<Point2> points{ { 0, 0 }, { 6, 0 }, { 0, 6 } };
  ags::SubmapOptions options;
  options.elementSize = 1.0;
  const ags::SubmapMesh mesh = ags::MeshSubmap(points, std::vector<bool>(3, true), { { 0, 1, 2 } }, options);
  ASSERT_EQ(mesh.faceTypes[0], ags::PatchType::Polygon);
  int sum = 0;
  for (const ags::SubmapEdgeCount& edge : mesh.edges)
  {
    sum += edge.count;
  }
  EXPECT_EQ(sum % 2, 0); // the triangle primitive's parity
  EXPECT_NEAR(MeshArea(mesh), 18.0, 1e-9);
  EXPECT_GT(ags::MinimumScaledJacobian(mesh.nodes, mesh.quads), 0.5);
  for (const auto& [edge, uses] : EdgeUses(mesh))
  {
    EXPECT_LE(uses, 2);
  }
}

TEST(MeshSubmap, ARightAngledTipsTriangleHasConvexPatchesWithoutSmoothing)
{
  // The arrow's head: its counts (9 a leg, 12 the base) give the tip's patch 6 cells a side
  // and the base corners' 3, far from the incircle's tangent points. With the centre at the
  // incentre the tip's patch was a dart: its TFI folded (min scaled Jacobian -0.33 with no
  // smoothing) and the smoothing left 0.55 at ElementSize 5, 0.17 at 0.625. Right triangles
  // are cut since (SplitRightTriangles) unless their legs are shorter than 6 sizes, as at
  // 7.5; at the finer sizes the primitives are the pieces in the sharp corners.
  const std::vector<Point2> points{ { 60, 0 }, { 90, 30 }, { 60, 60 } };
  for (double elementSize : { 7.5, 5.0, 2.5, 0.625 })
  {
    ags::SubmapOptions options;
    options.elementSize = elementSize;
    options.smoothingThreshold = 0.0; // only inverted cells would be smoothed
    const ags::SubmapMesh mesh = ags::MeshSubmap(points, std::vector<bool>(3, true), { { 0, 1, 2 } }, options);
    ASSERT_EQ(mesh.faceTypes[0], ags::PatchType::Polygon);
    EXPECT_EQ(mesh.faceTypes.size() == 1, elementSize == 7.5) << elementSize;
    EXPECT_EQ(std::count(mesh.smoothed.begin(), mesh.smoothed.end(), 1), 0) << elementSize;
    EXPECT_GT(ags::MinimumScaledJacobian(mesh.nodes, mesh.quads), 0.55) << elementSize;
    EXPECT_NEAR(MeshArea(mesh), 900.0, 1e-9);
  }
}

TEST(MeshSubmap, AMeshPastMaximumNodeCountIsRefusedBeforeItIsBuilt)
{
  // 6 x 6 at size 1e-9: about 3.6e19 nodes, refused from the interval targets.
  const std::vector<Point2> square{ { 0, 0 }, { 6, 0 }, { 6, 6 }, { 0, 6 } };
  ags::SubmapOptions options;
  options.elementSize = 1e-9;
  EXPECT_THROW(ags::MeshSubmap(square, std::vector<bool>(4, true), { { 0, 1, 2, 3 } }, options),
    ags::InputError);
  // At size 1, 49 nodes: within a limit of 49, not of 48.
  options.elementSize = 1.0;
  options.maximumNodeCount = 49;
  EXPECT_EQ(ags::MeshSubmap(square, std::vector<bool>(4, true), { { 0, 1, 2, 3 } }, options).nodes.size(), 49u);
  options.maximumNodeCount = 48;
  EXPECT_THROW(ags::MeshSubmap(square, std::vector<bool>(4, true), { { 0, 1, 2, 3 } }, options),
    ags::InputError);
}

TEST(MeshSubmap, ANaNSmoothingThresholdIsAnError)
{
  ags::SubmapOptions options;
  options.smoothingThreshold = std::nan("");
  EXPECT_THROW(ags::MeshSubmap({ { 0, 0 }, { 6, 0 }, { 0, 6 } }, std::vector<bool>(3, true), { { 0, 1, 2 } }, options),
    ags::InputError);
}

TEST(MeshSubmap, AFrozenEdgeKeepsItsCountAndOppositeSidesFollow)
{
  const LShape shape;
  ags::SubmapOptions options;
  options.elementSize = 2.5;
  // The bottom edge (points 0 to 1) frozen at 7 segments.
  const ags::EdgeDescriber describe = FrozenAt(shape.points, options.elementSize, { { { 0, 1 }, 7 } });
  const ags::SubmapMesh mesh = ags::MeshSubmap(shape.points, shape.vertices, shape.cycles, options, describe);
  for (const ags::SubmapEdgeCount& edge : mesh.edges)
  {
    if (mesh.vertexSource[edge.startNode] == 0 && mesh.vertexSource[edge.endNode] == 1)
    {
      EXPECT_EQ(edge.count, 7);
    }
  }
  EXPECT_NEAR(MeshArea(mesh), 300.0, 1e-9);
}

TEST(MeshSubmap, ContradictingFrozenCountsAreAnErrorNamingTheEdges)
{
  const LShape shape;
  ags::SubmapOptions options;
  options.elementSize = 2.5;
  // Bottom (0-1) at 7, the opposite side of the lower block (2-3 plus 3-6) can then not
  // be at 3 + 3.
  const ags::EdgeDescriber describe =
    FrozenAt(shape.points, options.elementSize, { { { 0, 1 }, 7 }, { { 2, 3 }, 3 }, { { 3, 6 }, 3 } });
  try
  {
    ags::MeshSubmap(shape.points, shape.vertices, shape.cycles, options, describe, {},
      [](std::size_t p) { return "input point " + std::to_string(p); });
    FAIL() << "no error";
  }
  catch (const ags::InputError& error)
  {
    const std::string message = error.what();
    EXPECT_NE(message.find("input point 0 to input point 1"), std::string::npos) << message;
    EXPECT_NE(message.find("input point 2 to input point 3"), std::string::npos) << message;
  }
}

TEST(MeshSubmap, AnisotropicSizesGradeTheSpacing)
{
  // One 10 × 10 map whose bottom asks for 0.5 at its left end and 2 at its right.
  const std::vector<Point2> points{ { 0, 0 }, { 10, 0 }, { 10, 10 }, { 0, 10 } };
  ags::SubmapOptions options;
  options.elementSize = 1.0;
  auto describe = [&](const std::vector<std::size_t>& chain, const std::vector<Point2>&, bool) {
    ags::EdgeDescription edge;
    for (std::size_t p : chain)
    {
      edge.curve.push_back(points[p]);
    }
    edge.startSize = edge.endSize = 1.0;
    if (chain.front() == 0 && chain.back() == 1)
    {
      edge.startSize = 0.5;
      edge.endSize = 2.0;
    }
    return edge;
  };
  const ags::SubmapMesh mesh =
    ags::MeshSubmap(points, std::vector<bool>(4, true), { { 0, 1, 2, 3 } }, options, describe);
  std::vector<double> bottom;
  for (const Point2& node : mesh.nodes)
  {
    if (node.y == 0.0)
    {
      bottom.push_back(node.x);
    }
  }
  std::sort(bottom.begin(), bottom.end());
  ASSERT_GE(bottom.size(), 4u);
  EXPECT_LT(bottom[1] - bottom[0], 0.8);
  EXPECT_GT(bottom[bottom.size() - 1] - bottom[bottom.size() - 2], 1.2);
  EXPECT_GT(ags::MinimumScaledJacobian(mesh.nodes, mesh.quads), 0.0);
}

TEST(MeshSubmap, TheRegionBesideAQuarterHoleIsSplitAtItsBendIntoMaps)
{
  // The arc's middle gets two lines along the tangents at its ends, and the corner block
  // between them is a square.
  const QuarterHoleRegion region;
  ags::SubmapOptions options;
  options.elementSize = 1.0;
  const ags::SubmapMesh mesh = ags::MeshSubmap(region.points, region.vertices, { region.cycle }, options);
  ASSERT_EQ(mesh.faceTypes.size(), 3u);
  for (ags::PatchType type : mesh.faceTypes)
  {
    EXPECT_EQ(type, ags::PatchType::Map);
  }
  EXPECT_GT(ags::MinimumScaledJacobian(mesh.nodes, mesh.quads), 0.5);
  const double arcMiddle = 5.0 * std::cos(ags::Pi / 4.0);
  std::size_t squareCorners = 0;
  for (const Point2& node : mesh.nodes)
  {
    squareCorners += (std::fabs(node.x - arcMiddle) < 1e-9 && node.y == 10.0) ||
      (node.x == 10.0 && std::fabs(node.y - arcMiddle) < 1e-9);
  }
  EXPECT_EQ(squareCorners, 2u);
}

TEST(MeshSubmap, FrozenCountsThatCannotAgreeNameThePointsTheSplitsAddedByTheirPlace)
{
  // The QuarterHoleRegion, its corner block's top and right edges (from
  // the plate's corner, point 2, to the points the bend's lines added, 12 and 13) frozen at
  // 3 and the two lines themselves (from the arc's middle, point 8) at 4: the block's
  // opposite sides cannot agree, maps or not, and the error names the added points by
  // their place, not by ids past the caller's points.
  const QuarterHoleRegion region;
  ags::SubmapOptions options;
  options.elementSize = 1.0;
  const ags::EdgeDescriber describe = [&](const std::vector<std::size_t>& chain, const std::vector<Point2>& positions, bool) {
    ags::EdgeDescription edge;
    edge.curve = positions;
    const std::set<std::size_t> ends{ chain.front(), chain.back() };
    for (const auto& [frozen, count] : { std::pair{ std::set<std::size_t>{ 2, 12 }, 3 }, { { 2, 13 }, 3 },
           { { 8, 12 }, 4 }, { { 8, 13 }, 4 } })
    {
      if (ends == frozen)
      {
        edge.frozenGroup = static_cast<long long>(chain.front() * 100 + chain.back());
        edge.frozenCount = count;
      }
    }
    return edge;
  };
  try
  {
    ags::MeshSubmap(region.points, region.vertices, { region.cycle }, options, describe, {},
      [&](std::size_t p) -> std::string {
        EXPECT_LT(p, region.points.size());
        return "input point " + std::to_string(p);
      },
      [](ags::Point2) { return std::string("the caller's place"); });
    FAIL() << "no error";
  }
  catch (const ags::InputError& error)
  {
    const std::string message = error.what();
    EXPECT_NE(message.find("no integer counts"), std::string::npos) << message;
    EXPECT_NE(message.find("a point stage 4 added at the caller's place"), std::string::npos) << message;
  }
}

TEST(MeshSubmap, ARoundFaceIsAnOGridOfFiveMaps)
{
  std::vector<Point2> oval;
  for (int k = 0; k < 40; ++k)
  {
    const double angle = 2.0 * ags::Pi * k / 40.0;
    oval.push_back({ 20 * std::cos(angle), 10 * std::sin(angle) });
  }
  std::vector<std::size_t> cycle(oval.size());
  for (std::size_t k = 0; k < cycle.size(); ++k)
  {
    cycle[k] = k;
  }
  ags::SubmapOptions options;
  options.elementSize = 2.0;
  const ags::SubmapMesh mesh = ags::MeshSubmap(oval, std::vector<bool>(oval.size(), false), { cycle }, options);
  EXPECT_EQ(mesh.faceTypes, std::vector<ags::PatchType>(5, ags::PatchType::Map));
  EXPECT_GT(ags::MinimumScaledJacobian(mesh.nodes, mesh.quads), 0.5);
}

TEST(GradedPositions, SpanTheLengthWithSizesInGeometricProgression)
{
  const std::vector<double> positions = ags::GradedPositions(10.0, 5, 1.0, 3.0);
  ASSERT_EQ(positions.size(), 6u);
  EXPECT_EQ(positions.front(), 0.0);
  EXPECT_EQ(positions.back(), 10.0);
  const double ratio = (positions[2] - positions[1]) / (positions[1] - positions[0]);
  EXPECT_NEAR((positions[5] - positions[4]) / (positions[4] - positions[3]), ratio, 1e-9);
  EXPECT_NEAR(ratio, std::pow(3.0, 0.25), 1e-9);
}

TEST(SmoothInterior, UntanglesAnInvertedNodeAndLeavesGoodCellsAlone)
{
  // A 2 × 2 grid of the unit square whose centre node is thrown outside its cells.
  std::vector<Point2> nodes{ { 0, 0 }, { 1, 0 }, { 2, 0 }, { 0, 1 }, { 2, 1 }, { 0, 2 }, { 1, 2 }, { 2, 2 }, { 1.9, 1.95 } };
  const std::vector<ags::Quad> quads{ { 0, 1, 8, 3 }, { 1, 2, 4, 8 }, { 3, 8, 6, 5 }, { 8, 4, 7, 6 } };
  ASSERT_LE(ags::MinimumScaledJacobian(nodes, quads), 0.0);
  const std::vector<bool> moved = ags::SmoothInterior(nodes, { 8 }, quads, 20);
  EXPECT_TRUE(moved[0]);
  EXPECT_NEAR(ags::MinimumScaledJacobian(nodes, quads), 1.0, 1e-6);
}

TEST(SmoothInterior, UntanglesANodeWhoseCentroidIsNoCure)
{
  // A distorted 2 × 2 grid: the centre node's cells are inverted at its neighbours'
  // centroid, so the Laplacian cannot help, but a position raising every corner exists.
  std::vector<Point2> nodes{ { -0.26, -0.52 }, { 1.42, 0.59 }, { 1.51, 0.36 }, { -0.11, 0.58 }, { 1.75, 1.32 },
    { 0.45, 1.45 }, { 1.14, 1.45 }, { 2.26, 1.8 }, { 1.05, 0.985 } };
  const std::vector<ags::Quad> quads{ { 0, 1, 8, 3 }, { 1, 2, 4, 8 }, { 3, 8, 6, 5 }, { 8, 4, 7, 6 } };
  ASSERT_LE(ags::MinimumScaledJacobian(nodes, quads), 0.0);
  const std::vector<bool> moved = ags::SmoothInterior(nodes, { 8 }, quads, 20);
  EXPECT_TRUE(moved[0]);
  EXPECT_GT(ags::MinimumScaledJacobian(nodes, quads), 0.0);
}

TEST(SmoothInterior, StopsWhenItsWorkIsSpent)
{
  // The first test's grid: with no work allowed the tangled node stays where it is.
  std::vector<Point2> nodes{ { 0, 0 }, { 1, 0 }, { 2, 0 }, { 0, 1 }, { 2, 1 }, { 0, 2 }, { 1, 2 }, { 2, 2 }, { 1.9, 1.95 } };
  const std::vector<ags::Quad> quads{ { 0, 1, 8, 3 }, { 1, 2, 4, 8 }, { 3, 8, 6, 5 }, { 8, 4, 7, 6 } };
  const std::vector<bool> moved = ags::SmoothInterior(nodes, { 8 }, quads, 20, 0);
  EXPECT_FALSE(moved[0]);
  EXPECT_EQ(nodes[8].x, 1.9);
  EXPECT_EQ(nodes[8].y, 1.95);
}

TEST(SmoothInterior, ATangledPatchStopsAtItsBudget)
{
  // A 100 x 100 grid whose interior nodes are thrown about by up to two cells: most of its
  // cells are inverted, and 100 sweeps of centroids then 8 of untangling would be some 10^6
  // node steps. A budget of 1,000 lets at most that many nodes move (a step each), and
  // leaves the patch no worse.
  constexpr std::size_t n = 100;
  std::vector<Point2> nodes;
  std::vector<std::size_t> movable;
  unsigned state = 12345;
  auto random = [&state]() {
    state = state * 1103515245u + 12345u;
    return static_cast<double>((state >> 8) & 0xffff) / 65535.0 - 0.5;
  };
  for (std::size_t j = 0; j <= n; ++j)
  {
    for (std::size_t i = 0; i <= n; ++i)
    {
      const bool interior = i > 0 && j > 0 && i < n && j < n;
      if (interior)
      {
        movable.push_back(nodes.size());
      }
      nodes.push_back({ static_cast<double>(i) + (interior ? 4.0 * random() : 0.0),
        static_cast<double>(j) + (interior ? 4.0 * random() : 0.0) });
    }
  }
  const std::vector<ags::Quad> quads = agstest::GridQuads(n);
  auto inverted = [&]() { return ags::FlatOrInvertedQuads(nodes, quads, 0, quads.size()); };
  const auto before = inverted();
  ASSERT_GT(before, quads.size() / 4);
  const std::vector<bool> moved = ags::SmoothInterior(nodes, movable, quads, 100, 1000);
  const auto movedCount = std::count(moved.begin(), moved.end(), true);
  EXPECT_GT(movedCount, 0);
  EXPECT_LE(movedCount, 1000);
  EXPECT_LE(inverted(), before);
}

/// A 4 x 2 rectangle whose bottom has a point in its middle (1), not a stage 1-3 vertex.
struct RectangleWithBottomMiddle
{
  std::vector<Point2> points{ { 0, 0 }, { 2, 0 }, { 4, 0 }, { 4, 2 }, { 0, 2 } };
  std::vector<bool> stageVertices{ true, false, true, true, true };
  std::vector<bool> sharpTurns{ false, true, false, false, false };
  std::vector<std::vector<std::size_t>> cycles{ { 0, 1, 2, 3, 4 } };

  /// Its mesh by MeshSubmapWithSharpTurns.
  ags::SubmapMesh Mesh(const ags::SubmapOptions& options, const ags::EdgeDescriber& describe = {}) const
  {
    return ags::MeshSubmapWithSharpTurns(this->points, this->stageVertices, this->sharpTurns, this->cycles, options, describe);
  }
};

bool IsVertex(const ags::SubmapMesh& mesh, long long point)
{
  return std::find(mesh.vertexSource.begin(), mesh.vertexSource.end(), point) != mesh.vertexSource.end();
}

TEST(MeshSubmap, ASliverWithTwoCornersGetsItsThirdAtItsBend)
{
  // Two sharp corners (5 and 9 degrees), a straight side between them and a longer side
  // bent by 13 degrees at (14.2, 9.2): a triangle primitive cornered at the middle of the
  // longer side, a corner of 180 degrees, turned all three quads over (a fuzz input).
  const std::vector<Point2> points{ { 0, 0 }, { 22.0 / 3.0, 4 }, { 44.0 / 3.0, 8 }, { 22, 12 }, { 14.2, 9.2 },
    { 7.1, 4.6 } };
  ags::SubmapOptions options;
  options.elementSize = 12.75;
  const ags::SubmapMesh mesh = ags::MeshSubmap(
    points, { true, false, false, true, false, false }, { { 0, 1, 2, 3, 4, 5 } }, options);
  EXPECT_EQ(ags::FlatOrInvertedQuads(mesh.nodes, mesh.quads, 0, mesh.quads.size()), 0u);
  EXPECT_TRUE(IsVertex(mesh, 4));
}

TEST(MeshSubmapWithSharpTurns, APointTurningSharplyIsAVertex)
{
  const RectangleWithBottomMiddle face;
  ags::SubmapOptions options;
  const ags::SubmapMesh mesh = face.Mesh(options);
  EXPECT_TRUE(IsVertex(mesh, 1));
  EXPECT_EQ(mesh.quads.size(), 8u);
  EXPECT_NEAR(MeshArea(mesh), 8.0, 1e-12);
}

TEST(MeshSubmapWithSharpTurns, WhereTheSharpTurnsLeaveNoCountsTheStagesVerticesMeshIt)
{
  // Every edge frozen at one segment: with point 1 a vertex the bottom has two edges, its
  // top one, and no counts agree; on the stages' vertices the bottom is one edge (0 to 2,
  // free) and takes the top's count.
  const RectangleWithBottomMiddle face;
  ags::SubmapOptions options;
  const ags::EdgeDescriber describe =
    FrozenAt(face.points, options.elementSize, { { { 0, 1 }, 1 }, { { 1, 2 }, 1 }, { { 3, 4 }, 1 } });
  EXPECT_THROW(ags::MeshSubmap(face.points, { true, true, true, true, true }, face.cycles, options, describe),
    ags::InputError);
  const ags::SubmapMesh mesh = face.Mesh(options, describe);
  EXPECT_FALSE(IsVertex(mesh, 1));
  EXPECT_EQ(mesh.quads.size(), 2u);
  EXPECT_NEAR(MeshArea(mesh), 8.0, 1e-12);
}

TEST(MeshSubmapWithSharpTurns, WhereTheStagesVerticesFailTooTheirErrorIsTheFaces)
{
  // The bottom (0 to 2 on the stages' vertices) at 2 segments, the top at 1: no counts
  // either way, and the error names the stages' edges, not the sharp turn's.
  const RectangleWithBottomMiddle face;
  ags::SubmapOptions options;
  const ags::EdgeDescriber describe = FrozenAt(
    face.points, options.elementSize, { { { 0, 1 }, 1 }, { { 1, 2 }, 1 }, { { 0, 2 }, 2 }, { { 3, 4 }, 1 } });
  try
  {
    face.Mesh(options, describe);
    FAIL() << "no error";
  }
  catch (const ags::InputError& error)
  {
    const std::string message = error.what();
    EXPECT_NE(message.find("point 2"), std::string::npos) << message;
    EXPECT_EQ(message.find("point 1 "), std::string::npos) << message;
  }
  // Without sharp turns there is no second try: the same error.
  EXPECT_THROW(ags::MeshSubmapWithSharpTurns(face.points, face.stageVertices, std::vector<bool>(5, false),
                 face.cycles, options, describe),
    ags::InputError);
}

} // namespace
