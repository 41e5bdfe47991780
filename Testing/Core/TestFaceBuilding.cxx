// SPDX-License-Identifier: GPL-3.0-or-later
// BuildFaces: orientation normalisation, holes, and grouping by containment or face id.
#include "CoreTestShapes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <ostream>
#include <random>
#include <string>
#include <vector>

namespace
{
using namespace agstest;
using ags::Face;
using ags::FaceLoop;

/// Expects `loop` to come from input loop `inputLoop`, as an outer loop
/// (counter-clockwise) or a hole (clockwise).
void ExpectLoop(const FaceLoop& loop, std::size_t inputLoop, bool isHole)
{
  EXPECT_EQ(loop.inputLoop, inputLoop);
  EXPECT_EQ(loop.isHole, isHole) << "input loop " << inputLoop;
  if (isHole)
  {
    EXPECT_LT(ags::TwiceSignedArea(loop.points), 0.0) << "hole, input loop " << inputLoop;
  }
  else
  {
    EXPECT_GT(ags::TwiceSignedArea(loop.points), 0.0) << "outer, input loop " << inputLoop;
  }
}

TEST(Orientation, ClockwiseInputGivesTheSameCountsAsCounterClockwise)
{
  const ags::ConcavityResult counterClockwise = Mark({ Loop(LShape()) }, 5.0);
  const ags::ConcavityResult clockwise = Mark({ Loop(Reversed(LShape())) }, 5.0);
  EXPECT_EQ(clockwise.cornerCount, counterClockwise.cornerCount);
  EXPECT_EQ(clockwise.reflexCornerCount, 1u);
  EXPECT_EQ(clockwise.virtualReflexCount, 0u);

  ASSERT_EQ(clockwise.faces.size(), 1u);
  const std::vector<ags::BoundaryNode> reflex =
    NodesOfKind(clockwise.faces[0], ags::VertexKind::Reflex);
  ASSERT_EQ(reflex.size(), 1u);
  EXPECT_LT(Distance(InSpace(clockwise.faces[0], reflex[0]), { 20, 20, 0 }), 1e-9);
}

TEST(Orientation, ClockwiseOuterLoopIsCounterClockwiseInTheFacePlane)
{
  const std::vector<Face> faces = ags::BuildFaces({ Loop(Reversed(LShape())) }, false);
  ASSERT_EQ(faces.size(), 1u);
  ExpectLoop(faces[0].loops.at(0), 0, false);
}

/// Orientations of the outer loop and the hole as given in the input.
struct OrientationCase
{
  std::string name;
  bool outerClockwise;
  bool holeClockwise;
};

/// Lets GoogleTest print the case by its name.
void PrintTo(const OrientationCase& testCase, std::ostream* os)
{
  *os << testCase.name;
}

class HoleOrientation : public ::testing::TestWithParam<OrientationCase>
{
};

TEST_P(HoleOrientation, OuterLoopEndsCounterClockwiseAndHoleClockwise)
{
  const Outline outer = Rectangle(0, 0, 100, 60);
  const Outline hole = Rectangle(20, 15, 50, 45);
  const std::vector<ags::InputLoop> loops{
    Loop(GetParam().outerClockwise ? Reversed(outer) : outer),
    Loop(GetParam().holeClockwise ? Reversed(hole) : hole),
  };
  const std::vector<Face> faces = ags::BuildFaces(loops, false);
  ASSERT_EQ(faces.size(), 1u);
  ASSERT_EQ(faces[0].loops.size(), 2u);
  ExpectLoop(faces[0].loops[0], 0, false);
  ExpectLoop(faces[0].loops[1], 1, true);
  // The outer loop gives the normal, so only a hole running its way is turned round.
  EXPECT_FALSE(faces[0].loops[0].reversed);
  EXPECT_EQ(faces[0].loops[1].reversed, GetParam().outerClockwise == GetParam().holeClockwise);
  // Reorienting keeps the first point first.
  const ags::Vec3 holeStart = faces[0].frame.ToSpace(faces[0].loops[1].points.front());
  EXPECT_LT(Distance(holeStart, { 20, 15, 0 }), 1e-9);

  const ags::ConcavityResult result = ags::MarkConcavity(faces, WithElementSize(5.0));
  EXPECT_EQ(result.reflexCornerCount, 4u);
  EXPECT_EQ(result.cornerCount, 8u);
}

INSTANTIATE_TEST_SUITE_P(AllInputOrientations, HoleOrientation,
  ::testing::Values(OrientationCase{ "OuterCcwHoleCcw", false, false },
    OrientationCase{ "OuterCcwHoleCw", false, true },
    OrientationCase{ "OuterCwHoleCcw", true, false },
    OrientationCase{ "OuterCwHoleCw", true, true }),
  [](const ::testing::TestParamInfo<OrientationCase>& test) { return test.param.name; });

TEST(ChainJoining, EverySegmentKeepsTheCellItCameFrom)
{
  // A square as three open polylines (cells 4, 5, 6), the second given backwards.
  const std::vector<ags::InputChain> chains{
    { { { 0, 0, 0 }, { 5, 0, 0 }, { 10, 0, 0 } }, 4, -1 },
    { { { 10, 10, 0 }, { 10, 0, 0 } }, 5, -1 },
    { { { 10, 10, 0 }, { 0, 10, 0 }, { 0, 0, 0 } }, 6, -1 },
  };
  const std::vector<ags::InputLoop> loops = ags::JoinChains(chains);
  ASSERT_EQ(loops.size(), 1u);
  const ags::InputLoop& loop = loops[0];
  ASSERT_EQ(loop.points.size(), 5u);
  ASSERT_EQ(loop.segmentCells.size(), 5u);
  const std::vector<long long> cells{ 4, 4, 5, 6, 6 }; // the last segment closes the loop
  for (std::size_t k = 0; k < 5; ++k)
  {
    EXPECT_EQ(loop.SegmentCell(k), cells[k]) << "segment " << k;
  }
  // A loop read from one cell has no list: every segment is its cell's.
  EXPECT_EQ(Loop(LShape()).SegmentCell(3), Loop(LShape()).sourceCell);
}

TEST(ChainJoining, PointIdsFollowThePoints)
{
  // The square of the test above, each chain with its own ids for the shared corners.
  const std::vector<ags::InputChain> chains{
    { { { 0, 0, 0 }, { 5, 0, 0 }, { 10, 0, 0 } }, 4, -1, { 10, 11, 12 } },
    { { { 10, 10, 0 }, { 10, 0, 0 } }, 5, -1, { 21, 20 } },
    { { { 10, 10, 0 }, { 0, 10, 0 }, { 0, 0, 0 } }, 6, -1, { 30, 31, 32 } },
  };
  const ags::InputLoop loop = ags::JoinChains(chains).at(0);
  // Where chains meet, the id in the chain joined first; the closing point is dropped.
  EXPECT_EQ(loop.pointIds, (std::vector<long long>{ 10, 11, 12, 21, 31 }));
  // Without ids on every chain, the loop has none.
  std::vector<ags::InputChain> partly = chains;
  partly[1].pointIds.clear();
  EXPECT_TRUE(ags::JoinChains(partly).at(0).pointIds.empty());
}

TEST(FaceGrouping, PlateWithTwoSlotsIsOneFaceWithTwoHoles)
{
  const std::vector<Face> faces = ags::BuildFaces(Loops(PlateWithSlots()), false);
  ASSERT_EQ(faces.size(), 1u);
  ASSERT_EQ(faces[0].loops.size(), 3u);
  ExpectLoop(faces[0].loops[0], 0, false);
  ExpectLoop(faces[0].loops[1], 1, true);
  ExpectLoop(faces[0].loops[2], 2, true);
}

TEST(FaceGrouping, IslandInsideAHoleIsAFaceOfItsOwn)
{
  const std::vector<Face> faces = ags::BuildFaces(
    Loops({ Rectangle(0, 0, 100, 100), Rectangle(20, 20, 80, 80), Rectangle(40, 40, 60, 60) }),
    false);
  ASSERT_EQ(faces.size(), 2u);
  ASSERT_EQ(faces[0].loops.size(), 2u);
  ExpectLoop(faces[0].loops[0], 0, false);
  ExpectLoop(faces[0].loops[1], 1, true);
  ASSERT_EQ(faces[1].loops.size(), 1u);
  ExpectLoop(faces[1].loops[0], 2, false);
  EXPECT_EQ(faces[0].faceId, 0);
  EXPECT_EQ(faces[1].faceId, 1);
}

TEST(FaceGrouping, IslandListedFirstStillNestsByContainment)
{
  const std::vector<Face> faces = ags::BuildFaces(
    Loops({ Rectangle(40, 40, 60, 60), Rectangle(20, 20, 80, 80), Rectangle(0, 0, 100, 100) }),
    false);
  // Faces follow the input order of their outer loops: the island's face comes first.
  ASSERT_EQ(faces.size(), 2u);
  ASSERT_EQ(faces[0].loops.size(), 1u);
  ExpectLoop(faces[0].loops[0], 0, false);
  ASSERT_EQ(faces[1].loops.size(), 2u);
  ExpectLoop(faces[1].loops[0], 2, false);
  ExpectLoop(faces[1].loops[1], 1, true);
}

TEST(FaceGrouping, TwoSquaresSideBySideAreTwoFaces)
{
  const std::vector<Face> faces =
    ags::BuildFaces(Loops({ Rectangle(0, 0, 10, 10), Rectangle(20, 0, 30, 10) }), false);
  ASSERT_EQ(faces.size(), 2u);
  for (std::size_t f = 0; f < 2; ++f)
  {
    ASSERT_EQ(faces[f].loops.size(), 1u);
    ExpectLoop(faces[f].loops[0], f, false);
  }
}

TEST(FaceGrouping, LoopsInDifferentPlanesAreDifferentFaces)
{
  const std::vector<Face> faces = ags::BuildFaces(
    { Loop(Rectangle(0, 0, 10, 10)), Loop(Rectangle(0, 0, 10, 10), InPlaneX(5.0)) }, false);
  ASSERT_EQ(faces.size(), 2u);
  EXPECT_NEAR(std::fabs(faces[0].frame.normal.z), 1.0, 1e-12);
  EXPECT_NEAR(std::fabs(faces[1].frame.normal.x), 1.0, 1e-12);
}

TEST(FaceGrouping, GroupingByFaceIdCarriesTheIdToFaceAndMarkedFace)
{
  const std::vector<ags::InputLoop> loops{
    Loop(Rectangle(0, 0, 10, 10), InXyPlane(), 7),
    Loop(Rectangle(20, 0, 30, 10), InXyPlane(), 3),
    Loop(Rectangle(2, 2, 5, 5), InXyPlane(), 7),
  };
  const std::vector<Face> faces = ags::BuildFaces(loops, true);
  ASSERT_EQ(faces.size(), 2u);
  EXPECT_EQ(faces[0].faceId, 7);
  ASSERT_EQ(faces[0].loops.size(), 2u);
  ExpectLoop(faces[0].loops[0], 0, false);
  ExpectLoop(faces[0].loops[1], 2, true);
  EXPECT_EQ(faces[1].faceId, 3);
  ASSERT_EQ(faces[1].loops.size(), 1u);
  ExpectLoop(faces[1].loops[0], 1, false);

  const ags::ConcavityResult result = ags::MarkConcavity(faces, WithElementSize(1.0));
  ASSERT_EQ(result.faces.size(), 2u);
  EXPECT_EQ(result.faces[0].faceId, 7);
  EXPECT_EQ(result.faces[1].faceId, 3);
}

TEST(FaceGrouping, FaceIdsKeepNestedOuterLoopsApart)
{
  // Containment would make the inner square a hole; its own face id makes it a face.
  const std::vector<ags::InputLoop> loops{
    Loop(Rectangle(0, 0, 100, 100), InXyPlane(), 1),
    Loop(Rectangle(20, 20, 80, 80), InXyPlane(), 1),
    Loop(Rectangle(40, 40, 60, 60), InXyPlane(), 2),
  };
  const std::vector<Face> faces = ags::BuildFaces(loops, true);
  ASSERT_EQ(faces.size(), 2u);
  EXPECT_EQ(faces[0].faceId, 1);
  EXPECT_EQ(faces[0].loops.size(), 2u);
  EXPECT_EQ(faces[1].faceId, 2);
  EXPECT_EQ(faces[1].loops.size(), 1u);
}

/// 300 plates side by side, every third with a hole, some given clockwise: enough loops
/// that BuildFaces checks them on several threads.
std::vector<ags::InputLoop> ManyPlates()
{
  std::vector<Outline> outlines;
  for (int i = 0; i < 300; ++i)
  {
    const double x = 20.0 * i;
    outlines.push_back(i % 2 ? Reversed(Rectangle(x, 0, x + 10, 10)) : Rectangle(x, 0, x + 10, 10));
    if (i % 3 == 0)
    {
      outlines.push_back(Rectangle(x + 2, 2, x + 5, 5));
    }
  }
  return Loops(outlines);
}

TEST(FaceGrouping, FacesDoNotDependOnTheThreads)
{
  const std::vector<ags::InputLoop> loops = ManyPlates();
  const std::vector<Face> one = ags::BuildFaces(loops, false, {}, 1);
  ASSERT_EQ(one.size(), 300u);
  for (unsigned threads : { 2u, 7u })
  {
    const std::vector<Face> many = ags::BuildFaces(loops, false, {}, threads);
    ASSERT_EQ(many.size(), one.size()) << threads << " threads";
    for (std::size_t f = 0; f < one.size(); ++f)
    {
      EXPECT_EQ(many[f].faceId, one[f].faceId);
      ASSERT_EQ(many[f].loops.size(), one[f].loops.size()) << "face " << f;
      for (std::size_t l = 0; l < one[f].loops.size(); ++l)
      {
        EXPECT_EQ(many[f].loops[l].inputLoop, one[f].loops[l].inputLoop);
        EXPECT_EQ(many[f].loops[l].reversed, one[f].loops[l].reversed);
        const std::vector<ags::Point2>& a = many[f].loops[l].points;
        const std::vector<ags::Point2>& b = one[f].loops[l].points;
        EXPECT_TRUE(std::equal(a.begin(), a.end(), b.begin(), b.end(),
          [](ags::Point2 p, ags::Point2 q) { return p.x == q.x && p.y == q.y; }))
          << "face " << f << ", loop " << l;
      }
    }
  }
}

TEST(FaceGrouping, TheErrorIsThatOfTheFirstBadLoopOnAnyNumberOfThreads)
{
  std::vector<ags::InputLoop> loops = ManyPlates();
  // Two bad loops far apart (in different threads' chunks): the first is reported.
  loops[40].points[1] = loops[40].points[0];
  loops[350].points[2].x = std::nan("");
  for (unsigned threads : { 1u, 2u, 7u })
  {
    try
    {
      ags::BuildFaces(loops, false, {}, threads);
      ADD_FAILURE() << "no error on " << threads << " threads";
    }
    catch (const ags::InputError& error)
    {
      EXPECT_NE(std::string(error.what()).find("loop 40"), std::string::npos) << error.what();
      EXPECT_NE(std::string(error.what()).find("duplicate consecutive points"), std::string::npos)
        << error.what();
    }
  }
}

TEST(CharacteristicLength, OfALoopEqualsThatOfItsPointsOnSimplePolygons)
{
  // The linear hull of a simple polygon (Melkman's) against CGAL's of its points, bit for
  // bit: star-shaped polygons (no angular gap of a half-turn), with points inserted inside
  // edges (collinear with their neighbours) and any first point, and rectangles turned.
  std::mt19937 random(7);
  std::uniform_real_distribution<double> turn(0.0, 2.0 * ags::Pi);
  std::uniform_real_distribution<double> radius(0.2, 1.0);
  int compared = 0;
  while (compared < 2000)
  {
    std::vector<double> angles(3 + random() % 40);
    for (double& angle : angles)
    {
      angle = turn(random);
    }
    std::sort(angles.begin(), angles.end());
    bool wide = 2.0 * ags::Pi - angles.back() + angles.front() >= ags::Pi;
    for (std::size_t i = 1; i < angles.size(); ++i)
    {
      wide = wide || angles[i] - angles[i - 1] >= ags::Pi;
    }
    if (wide)
    {
      continue;
    }
    Outline star;
    for (const double angle : angles)
    {
      const double r = radius(random);
      star.push_back({ r * std::cos(angle), r * std::sin(angle) });
      if (random() % 3 == 0 && star.size() > 1)
      {
        const ags::Point2 a = star[star.size() - 2];
        const ags::Point2 b = star.back();
        star.insert(star.end() - 1, { 0.5 * (a.x + b.x), 0.5 * (a.y + b.y) });
      }
    }
    std::rotate(star.begin(), star.begin() + static_cast<std::ptrdiff_t>(random() % star.size()), star.end());
    EXPECT_EQ(ags::CharacteristicLengthOfLoop(star), ags::CharacteristicLength(star)) << "star " << compared;
    ++compared;
  }
  for (int k = 0; k < 50; ++k)
  {
    Outline rectangle; // nodes along the edges, from the middle of one
    const double c = std::cos(0.3 * k);
    const double s = std::sin(0.3 * k);
    for (const ags::Point2& p : Rectangle(0, 0, 1 + k, 2 + k % 7))
    {
      rectangle.push_back({ c * p.x - s * p.y + 1e3, s * p.x + c * p.y - 7 });
    }
    Outline discretized;
    for (std::size_t i = 0; i < rectangle.size(); ++i)
    {
      const ags::Point2 a = rectangle[i];
      const ags::Point2 b = rectangle[(i + 1) % rectangle.size()];
      for (int j = 0; j < 5; ++j)
      {
        discretized.push_back({ a.x + 0.2 * j * (b.x - a.x), a.y + 0.2 * j * (b.y - a.y) });
      }
    }
    std::rotate(discretized.begin(), discretized.begin() + k % 20, discretized.end());
    EXPECT_EQ(ags::CharacteristicLengthOfLoop(discretized), ags::CharacteristicLength(discretized)) << "rectangle " << k;
  }
  const Outline collinear{ { 0, 0 }, { 1, 1 }, { 2, 2 } };
  EXPECT_EQ(ags::CharacteristicLengthOfLoop(collinear), ags::CharacteristicLength(collinear));
}

} // namespace
