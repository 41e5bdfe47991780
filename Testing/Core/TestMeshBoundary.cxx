// SPDX-License-Identifier: GPL-3.0-or-later
// Places on the input boundary (PlaceAtArclength, InputBoundary::Follow) and the boundary of
// a quad mesh (BoundaryCycles, PlaceCycle): where the input's own arrays reach the mesh.
#include "CoreTestShapes.h"
#include "InputBoundary.h"
#include "MeshBoundary.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace
{

/// A loop of the input boundary through `points`, one input cell per segment.
ags::InputBoundaryLoop LoopThrough(const std::vector<ags::Vec3>& points)
{
  ags::InputBoundaryLoop loop;
  loop.points = points;
  loop.targetSize.assign(points.size(), 0.0);
  loop.frozenCount.assign(points.size(), 0);
  for (std::size_t k = 0; k < points.size(); ++k)
  {
    loop.edgeId.push_back(static_cast<long long>(k));
  }
  return loop;
}

/// A square of side 10, counter-clockwise from the origin, with a point in the middle of
/// its bottom side: arclengths 0, 5, 10, 20, 30, back to 0 at 40.
ags::InputBoundary Square()
{
  return ags::InputBoundary({ LoopThrough({ { 0, 0, 0 }, { 5, 0, 0 }, { 10, 0, 0 }, { 10, 10, 0 }, { 0, 10, 0 } }) });
}

/// The node marks of a grid: on its outer boundary, and round the hole.
std::vector<unsigned char> OnGridBoundary(std::size_t n, bool hole)
{
  std::vector<unsigned char> on((n + 1) * (n + 1), 0);
  for (std::size_t j = 0; j <= n; ++j)
  {
    for (std::size_t i = 0; i <= n; ++i)
    {
      const bool outer = i == 0 || j == 0 || i == n || j == n;
      const bool aroundHole = hole && (i == n / 2 || i == n / 2 + 1) && (j == n / 2 || j == n / 2 + 1);
      on[j * (n + 1) + i] = outer || aroundHole ? 1 : 0;
    }
  }
  return on;
}

TEST(PlaceAtArclength, InputPointsAreExactlyTheirSegmentsStart)
{
  const std::vector<double> at{ 0.0, 5.0, 10.0, 20.0, 30.0, 40.0 };
  for (std::size_t k = 0; k < 5; ++k)
  {
    const ags::InputPlace place = ags::PlaceAtArclength(at, at[k]);
    EXPECT_EQ(place.segment, k);
    EXPECT_EQ(place.t, 0.0);
  }
  const ags::InputPlace middle = ags::PlaceAtArclength(at, 15.0);
  EXPECT_EQ(middle.segment, 2u);
  EXPECT_DOUBLE_EQ(middle.t, 0.5);
  // The loop's length and beyond wrap round to its start; negative values from its end.
  EXPECT_EQ(ags::PlaceAtArclength(at, 40.0).segment, 0u);
  EXPECT_EQ(ags::PlaceAtArclength(at, 42.5).segment, 0u);
  EXPECT_DOUBLE_EQ(ags::PlaceAtArclength(at, 42.5).t, 0.5);
  EXPECT_EQ(ags::PlaceAtArclength(at, -5.0).segment, 4u);
  EXPECT_DOUBLE_EQ(ags::PlaceAtArclength(at, -5.0).t, 0.5);
}

TEST(InputBoundaryFollow, FindsPointsOnTheSegmentsBetweenTwoPlaces)
{
  const ags::InputBoundary square = Square();
  const auto follow = [&square](double from, double to, const std::vector<ags::Vec3>& points) {
    std::vector<double> s{ -1.0 }; // whatever it held goes
    square.Follow(0, from, to, points, s);
    return s;
  };
  // From the bottom side's middle point round the corner (10, 0) up to (10, 10).
  const std::vector<double> s = follow(5.0, 20.0, { { 7.5, 0, 0 }, { 10, 0, 0 }, { 10, 2.5, 0 }, { 10, 9, 0 } });
  ASSERT_EQ(s.size(), 4u);
  EXPECT_DOUBLE_EQ(s[0], 7.5);
  EXPECT_DOUBLE_EQ(s[1], 10.0);
  EXPECT_DOUBLE_EQ(s[2], 12.5);
  EXPECT_DOUBLE_EQ(s[3], 19.0);
  // Past the loop's start: the arclengths wrap round.
  const std::vector<double> wrapped = follow(30.0, 5.0, { { 0, 5, 0 }, { 0, 0, 0 }, { 2, 0, 0 } });
  EXPECT_DOUBLE_EQ(wrapped[0], 35.0);
  EXPECT_DOUBLE_EQ(wrapped[1], 0.0);
  EXPECT_DOUBLE_EQ(wrapped[2], 2.0);
  // The whole loop from inside a segment, back into it.
  const std::vector<double> round =
    follow(7.0, 7.0, { { 9, 0, 0 }, { 10, 5, 0 }, { 5, 10, 0 }, { 0, 5, 0 }, { 1, 0, 0 }, { 6, 0, 0 } });
  EXPECT_EQ(round, (std::vector<double>{ 9.0, 15.0, 25.0, 35.0, 1.0, 6.0 }));
  EXPECT_TRUE(follow(0.0, 10.0, {}).empty());
}

TEST(InputBoundaryFollow, AnArcOfManySegments)
{
  // A circle of 360 facets, radius 1: points on the facets, round from facet 10 to 350.
  std::vector<ags::Vec3> circle;
  for (int k = 0; k < 360; ++k)
  {
    const double a = k * M_PI / 180.0;
    circle.push_back({ std::cos(a), std::sin(a), 0.0 });
  }
  const ags::InputBoundary boundary({ LoopThrough(circle) });
  const double facet = ags::Length(circle[1] - circle[0]);
  std::vector<ags::Vec3> points;
  for (int k = 20; k < 350; k += 7)
  {
    points.push_back(circle[k] + 0.25 * (circle[k + 1] - circle[k]));
  }
  std::vector<double> s;
  boundary.Follow(0, 10 * facet, 350 * facet, points, s);
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    EXPECT_NEAR(s[i], (20 + 7 * static_cast<double>(i) + 0.25) * facet, 1e-12) << "point " << i;
  }
}

TEST(BoundaryCycles, GridWithAHoleHasTwoWalksWithTheMeshOnTheirLeft)
{
  const std::vector<ags::Quad> quads = agstest::GridQuads(3, true);
  const std::vector<ags::BoundaryCycle> cycles = ags::BoundaryCycles(quads, OnGridBoundary(3, true));
  ASSERT_EQ(cycles.size(), 2u);
  // The outer walk from node 0, counter-clockwise along the bottom row: 12 edges.
  EXPECT_EQ(cycles[0].nodes, (std::vector<std::size_t>{ 0, 1, 2, 3, 7, 11, 15, 14, 13, 12, 8, 4 }));
  // Round the hole clockwise, from its lowest node (5): 5 -> 9 -> 10 -> 6.
  EXPECT_EQ(cycles[1].nodes, (std::vector<std::size_t>{ 5, 9, 10, 6 }));
  // Each edge's quad has the edge, in its own direction.
  for (const ags::BoundaryCycle& cycle : cycles)
  {
    for (std::size_t k = 0; k < cycle.nodes.size(); ++k)
    {
      const ags::Quad& quad = quads[cycle.quads[k]];
      bool found = false;
      for (std::size_t c = 0; c < 4; ++c)
      {
        found = found || (quad[c] == cycle.nodes[k] && quad[(c + 1) % 4] == cycle.nodes[(k + 1) % cycle.nodes.size()]);
      }
      EXPECT_TRUE(found) << "edge " << k << " from node " << cycle.nodes[k];
    }
  }
  // A strip one quad wide: its edges across join boundary nodes but have two quads.
  EXPECT_EQ(ags::BoundaryCycles(agstest::GridQuads(1), { 1, 1, 1, 1 }).at(0).nodes.size(), 4u);
}

TEST(BoundaryCycles, ABranchingBoundaryIsALogicError)
{
  // Two quads touching at one node (4): the boundary meets itself there.
  const std::vector<ags::Quad> quads{ { 0, 1, 4, 3 }, { 4, 5, 8, 7 } };
  EXPECT_THROW(ags::BoundaryCycles(quads, std::vector<unsigned char>(9, 1)), std::logic_error);
}

TEST(PlaceCycle, NodesBetweenKnownPlacesAreFoundOnTheInput)
{
  // The 2 x 2 grid over the square [0, 10]^2 (nodes 5 apart), its corners known.
  const ags::InputBoundary square = Square();
  const std::vector<ags::BoundaryCycle> cycles = ags::BoundaryCycles(agstest::GridQuads(2), OnGridBoundary(2, false));
  ASSERT_EQ(cycles.size(), 1u);
  const auto position = [](std::size_t n) { return ags::Vec3{ 5.0 * (n % 3), 5.0 * (n / 3), 0.0 }; };
  const auto corners = [](std::size_t n) {
    const double s[] = { 0, -1, 10, -1, -1, -1, 30, -1, 20 };
    return s[n] >= 0 ? ags::BoundaryPlace{ 0, s[n] } : ags::BoundaryPlace{};
  };
  const std::vector<ags::BoundaryPlace> places = ags::PlaceCycle(square, cycles[0], corners, position);
  // Walk 0, 1, 2, 5, 8, 7, 6, 3.
  const std::vector<double> expected{ 0, 5, 10, 15, 20, 25, 30, 35 };
  ASSERT_EQ(places.size(), expected.size());
  for (std::size_t k = 0; k < places.size(); ++k)
  {
    EXPECT_EQ(places[k].loop, 0);
    EXPECT_DOUBLE_EQ(places[k].s, expected[k]) << "node " << cycles[0].nodes[k];
  }
  // One known place: the others are found round the whole loop from it.
  const auto one = [](std::size_t n) { return n == 2 ? ags::BoundaryPlace{ 0, 10.0 } : ags::BoundaryPlace{}; };
  EXPECT_DOUBLE_EQ(ags::PlaceCycle(square, cycles[0], one, position)[1].s, 5.0);
  // None known: no places.
  const auto none = [](std::size_t) { return ags::BoundaryPlace{}; };
  EXPECT_EQ(ags::PlaceCycle(square, cycles[0], none, position)[3].loop, -1);
}

} // namespace
