// SPDX-License-Identifier: GPL-3.0-or-later
// The exact partition check: good partitions pass (T-junctions, a part walking a bridge
// both ways), and each kind of bad one is named: overlaps (crossing, nested, identical,
// touching from the same side), gaps, edges walked twice or against the boundary, parts
// that are not simple (small parts by their own test, compared with CGAL's on random ones).
#include "PartitionCheck.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace
{
using ags::Point2;
using Ids = std::vector<std::size_t>;

/// The square [0, 2] x [0, 2] with its edge midpoints and centre:
///   6 5 4
///   7 8 3
///   0 1 2
const std::vector<Point2> Grid{ { 0, 0 }, { 1, 0 }, { 2, 0 }, { 2, 1 }, { 2, 2 }, { 1, 2 }, { 0, 2 },
  { 0, 1 }, { 1, 1 } };
const std::vector<Ids> Square{ { 0, 1, 2, 3, 4, 5, 6, 7 } };

std::string Check(const std::vector<Ids>& polygons, const std::vector<Ids>& loops = Square,
  const std::vector<Point2>& points = Grid,
  ags::OverlapTest overlapTest = ags::OverlapTest::WhereUnproven)
{
  return ags::CheckPartition(points, loops, polygons, overlapTest);
}

TEST(CheckPartition, PassesFourQuarters)
{
  EXPECT_EQ(Check({ { 0, 1, 8, 7 }, { 1, 2, 3, 8 }, { 8, 3, 4, 5 }, { 7, 8, 5, 6 } }), "");
}

TEST(CheckPartition, PassesATJunction)
{
  // The bottom half, and the top half cut in two: the cut ends on the middle line at 8.
  EXPECT_EQ(Check({ { 0, 1, 2, 3, 8, 7 }, { 7, 8, 5, 6 }, { 8, 3, 4, 5 } }), "");
}

TEST(CheckPartition, PassesAPartThatWalksABridgeBothWays)
{
  // The square [0, 4]^2 with the hole [1, 3]^2 (clockwise), joined by the bridge 0-4.
  const std::vector<Point2> points{ { 0, 0 }, { 4, 0 }, { 4, 4 }, { 0, 4 }, { 1, 1 }, { 1, 3 },
    { 3, 3 }, { 3, 1 } };
  const std::vector<Ids> loops{ { 0, 1, 2, 3 }, { 4, 5, 6, 7 } };
  EXPECT_EQ(Check({ { 0, 1, 2, 3, 0, 4, 5, 6, 7, 4 } }, loops, points), "");
}

TEST(CheckPartition, FindsAnEdgeWalkedTwiceTheSameWay)
{
  // The bottom half, and the bottom-left quarter on top of it.
  const std::string problem = Check({ { 0, 1, 2, 3, 8, 7 }, { 0, 1, 8, 7 }, { 7, 8, 5, 6 } });
  EXPECT_NE(problem.find("the same way"), std::string::npos) << problem;
}

std::pair<std::size_t, std::size_t> Overlap(const std::vector<Ids>& polygons,
  const std::vector<Point2>& points = Grid)
{
  return ags::FirstOverlap(points, polygons);
}
const std::pair<std::size_t, std::size_t> None{ ags::NoPart, ags::NoPart };
std::pair<std::size_t, std::size_t> Parts(std::size_t a, std::size_t b)
{
  return { a, b };
}

TEST(FirstOverlap, NoneBetweenNeighboursSharingAnEdgeAVertexOrPartOfAnEdge)
{
  EXPECT_EQ(Overlap({ { 0, 1, 8, 7 }, { 1, 2, 3, 8 }, { 8, 3, 4, 5 }, { 7, 8, 5, 6 } }), None);
  // The bottom half against the top-left quarter: they share the piece 7-8 of its edge.
  EXPECT_EQ(Overlap({ { 0, 2, 3, 8, 7 }, { 7, 8, 5, 6 } }), None);
  // The bottom-left and the top-right quarters touch at the centre only.
  EXPECT_EQ(Overlap({ { 0, 1, 8, 7 }, { 8, 3, 4, 5 } }), None);
}

TEST(FirstOverlap, FindsCrossingIdenticalNestedAndSameSideParts)
{
  // Triangles on crossing diagonals.
  EXPECT_EQ(Overlap({ { 0, 2, 4 }, { 2, 4, 6 }, { 0, 1, 8, 7 } }), Parts(0, 1));
  // The same quarter twice.
  EXPECT_EQ(Overlap({ { 8, 3, 4, 5 }, { 0, 1, 8, 7 }, { 0, 1, 8, 7 } }), Parts(1, 2));
  // A quarter inside the whole square, touching it along two sides from the same side.
  EXPECT_EQ(Overlap({ { 0, 2, 4, 6 }, { 0, 1, 8, 7 } }), Parts(0, 1));
  // A square strictly inside another, no boundary shared.
  const std::vector<Point2> nested{ { 0, 0 }, { 4, 0 }, { 4, 4 }, { 0, 4 }, { 1, 1 }, { 2, 1 },
    { 2, 2 }, { 1, 2 } };
  EXPECT_EQ(Overlap({ { 4, 5, 6, 7 }, { 0, 1, 2, 3 } }, nested), Parts(0, 1));
  // The bottom half and the top half pushed down onto it by half a unit.
  const std::vector<Point2> shifted{ { 0, 0 }, { 2, 0 }, { 2, 1 }, { 0, 1 }, { 0, 0.5 },
    { 2, 0.5 }, { 2, 2 }, { 0, 2 } };
  EXPECT_EQ(Overlap({ { 0, 1, 2, 3 }, { 4, 5, 6, 7 } }, shifted), Parts(0, 1));
}

TEST(FirstOverlap, FindsOverlapsOfAPartTooLargeToScanWhole)
{
  // A strip [0, 100] x [0, 1] with a point every 0.5 along its top (a part with an edge
  // grid), 100 unit squares on it sharing those points, and one more square that sinks
  // into the strip.
  std::vector<Point2> points{ { 0, 0 }, { 100, 0 } };
  Ids strip{ 0, 1 };
  for (int k = 200; k >= 0; --k)
  {
    strip.push_back(points.size());
    points.push_back({ 0.5 * k, 1.0 });
  }
  const std::size_t topRow = points.size();
  for (int k = 0; k <= 100; ++k)
  {
    points.push_back({ 1.0 * k, 2.0 });
  }
  std::vector<Ids> polygons{ strip };
  for (std::size_t k = 0; k < 100; ++k)
  {
    // Square [k, k + 1] x [1, 2]: its bottom runs through the strip's points 2k .. 2k + 2.
    const std::size_t bottomLeft = 2 + (200 - 2 * k);
    polygons.push_back({ bottomLeft, bottomLeft - 1, bottomLeft - 2, topRow + k + 1, topRow + k });
  }
  EXPECT_EQ(Overlap(polygons, points), None);
  const std::size_t sunk = points.size();
  points.insert(points.end(), { { 40.25, 0.5 }, { 40.75, 0.5 }, { 40.75, 1.5 }, { 40.25, 1.5 } });
  polygons.push_back({ sunk, sunk + 1, sunk + 2, sunk + 3 });
  const auto found = Overlap(polygons, points);
  EXPECT_EQ(found.first, 0u);
  EXPECT_TRUE(found.second == polygons.size() - 1 || found.second == 41u) << found.second;
}

TEST(FirstOverlap, SeesAcrossABridgeWalkedBothWays)
{
  // The square [0, 4]^2 with the hole [1, 3]^2 joined by the bridge 0-4: a part inside the
  // hole does not overlap it, a part over its bridge does.
  const std::vector<Point2> points{ { 0, 0 }, { 4, 0 }, { 4, 4 }, { 0, 4 }, { 1, 1 }, { 1, 3 },
    { 3, 3 }, { 3, 1 }, { 0.2, 0.5 }, { 0.5, 0.2 }, { 0.5, 0.5 } };
  const Ids bridged{ 0, 1, 2, 3, 0, 4, 5, 6, 7, 4 };
  EXPECT_EQ(Overlap({ bridged, { 4, 7, 6, 5 } }, points), None);
  EXPECT_EQ(Overlap({ bridged, { 8, 9, 10 } }, points).first, 0u);
}

TEST(CheckPartition, FindsAGap)
{
  // Three quarters: the boundary around the fourth belongs to no part.
  const std::string problem = Check({ { 0, 1, 8, 7 }, { 1, 2, 3, 8 }, { 8, 3, 4, 5 } });
  EXPECT_NE(problem.find("belongs to no virtual face"), std::string::npos) << problem;
}

TEST(CheckPartition, FindsAClockwiseOrSelfCrossingPart)
{
  EXPECT_NE(Check({ { 7, 8, 1, 0 } }).find("counter-clockwise"), std::string::npos);
  // A bow tie of positive area.
  const std::vector<Point2> points{ { 0, 0 }, { 3, 0 }, { 1, 1 }, { 1, -1 } };
  EXPECT_NE(Check({ { 0, 1, 2, 3 } }, { { 0, 1, 2, 3 } }, points).find("simple"),
    std::string::npos);
}

TEST(CheckPartition, JudgesASliverByItsExactOrientation)
{
  // The sliver O, P, Q turns left by 2^-104 in twice its area, below the rounding of
  // (1 - e)(1 + e) = 1 (e = 2^-52): the floating-point sum is 0. Walked the other way it
  // turns right by as much.
  const double e = std::ldexp(1.0, -52);
  const std::vector<Point2> points{ { 0, 0 }, { 1, 1 - e }, { 1 + e, 1 }, { 0, 2 } };
  EXPECT_EQ(Check({ { 0, 1, 2 }, { 0, 2, 3 } }, { { 0, 1, 2, 3 } }, points), "");
  const std::vector<Point2> mirrored{ { 0, 0 }, { 1 + e, 1 }, { 1, 1 - e }, { 2, 0 } };
  EXPECT_NE(Check({ { 0, 1, 2 }, { 0, 2, 3 } }, { { 0, 3, 2, 1 } }, mirrored).find("counter-clockwise"),
    std::string::npos);
}

TEST(CheckPartition, FindsAPartRunningAgainstTheBoundary)
{
  // The square [0, 4]^2 with the hole [1, 3]^2, and a part filling the hole: it walks the
  // hole's edges against the boundary (and the areas do not add up either).
  const std::vector<Point2> points{ { 0, 0 }, { 4, 0 }, { 4, 4 }, { 0, 4 }, { 1, 1 }, { 1, 3 },
    { 3, 3 }, { 3, 1 } };
  const std::vector<Ids> loops{ { 0, 1, 2, 3 }, { 4, 5, 6, 7 } };
  const std::string problem = Check({ { 0, 1, 2, 3, 0, 4, 5, 6, 7, 4 }, { 4, 7, 6, 5 } }, loops, points);
  EXPECT_NE(problem.find("against the boundary"), std::string::npos) << problem;
}

TEST(CheckPartition, FindsSmallPartsThatFoldBackOrTouchThemselves)
{
  // (0, 0) -> (2, 0) -> (1, 0) folds back along the bottom; (2, 0) on the bottom edge of
  // the second part touches it from its fourth corner.
  for (const std::vector<Point2>& points : { std::vector<Point2>{ { 0, 0 }, { 2, 0 }, { 1, 0 }, { 1, 1 } },
         std::vector<Point2>{ { 0, 0 }, { 4, 0 }, { 4, 2 }, { 2, 0 }, { 2, 3 }, { 0, 3 } } })
  {
    Ids part(points.size());
    for (std::size_t k = 0; k < part.size(); ++k)
    {
      part[k] = k;
    }
    const std::string problem = Check({ part }, { part }, points);
    EXPECT_NE(problem.find("not a simple polygon"), std::string::npos) << problem;
  }
}

TEST(CheckPartition, JudgesSimplicityAsCgalDoes)
{
  // Random polygons of 3 to 12 corners on a 4 x 4 lattice, rich in collinear and repeated
  // points: the check's own test (up to 8 corners) and CGAL::is_simple_2 (above) agree.
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::mt19937 random(7);
  std::uniform_int_distribution<int> coordinate(0, 3);
  std::uniform_int_distribution<std::size_t> corners(3, 12);
  std::size_t simple = 0;
  std::size_t tested = 0;
  for (int trial = 0; trial < 20000; ++trial)
  {
    std::vector<Point2> points(corners(random));
    std::vector<Kernel::Point_2> cgalPoints;
    for (Point2& p : points)
    {
      p = { static_cast<double>(coordinate(random)), static_cast<double>(coordinate(random)) };
      cgalPoints.emplace_back(p.x, p.y);
    }
    Ids part(points.size());
    for (std::size_t k = 0; k < part.size(); ++k)
    {
      part[k] = k;
    }
    const std::string problem = Check({ part }, { part }, points);
    if (problem.find("counter-clockwise") != std::string::npos)
    {
      continue; // the check stops before the simplicity test
    }
    const bool cgalSimple = CGAL::is_simple_2(cgalPoints.begin(), cgalPoints.end(), Kernel());
    EXPECT_EQ(problem.find("not a simple polygon") == std::string::npos, cgalSimple)
      << "trial " << trial << ": " << problem;
    simple += cgalSimple ? 1 : 0;
    ++tested;
  }
  EXPECT_GT(simple, 100u);
  EXPECT_GT(tested - simple, 100u);
}

TEST(CheckPartition, PassesABridgedPartAroundASliverInBothModes)
{
  // The bridged square of the tests above, its bridge widened into a sliver that is a part
  // of its own: the part around it walks no edge twice but repeats the sliver's ends.
  EXPECT_TRUE(ags::WalksAnEdgeBothWays({ 0, 1, 2, 3, 0, 4, 5, 6, 7, 4 }));
  EXPECT_FALSE(ags::WalksAnEdgeBothWays({ 0, 1, 8, 7 }));
  const std::vector<Point2> points{ { 0, 0 }, { 4, 0 }, { 4, 4 }, { 0, 4 }, { 1, 1 }, { 1, 3 },
    { 3, 3 }, { 3, 1 }, { 0.2, 0.5 }, { 0.5, 0.2 } };
  const std::vector<Ids> loops{ { 0, 1, 2, 3 }, { 4, 5, 6, 7 } };
  const std::vector<Ids> parts{ { 0, 1, 2, 3, 0, 8, 4, 5, 6, 7, 4, 9 }, { 0, 9, 4, 8 } };
  EXPECT_TRUE(ags::WalksAnEdgeBothWays(parts[0]));
  for (auto mode : { ags::OverlapTest::WhereUnproven, ags::OverlapTest::EveryPair })
  {
    EXPECT_EQ(Check(parts, loops, points, mode), "");
  }
}

TEST(CheckPartition, FindsTheSameFirstProblemOnAnyNumberOfThreads)
{
  // The square [0, 150]^2 cut into unit squares, row by row: 22,500 parts, enough for the
  // parts' own checks to take three threads.
  constexpr std::size_t n = 150;
  std::vector<Point2> points;
  for (std::size_t y = 0; y <= n; ++y)
  {
    for (std::size_t x = 0; x <= n; ++x)
    {
      points.push_back({ static_cast<double>(x), static_cast<double>(y) });
    }
  }
  auto at = [&](std::size_t x, std::size_t y) { return y * (n + 1) + x; };
  Ids boundary;
  for (std::size_t x = 0; x < n; ++x)
  {
    boundary.push_back(at(x, 0));
  }
  for (std::size_t y = 0; y < n; ++y)
  {
    boundary.push_back(at(n, y));
  }
  for (std::size_t x = n; x > 0; --x)
  {
    boundary.push_back(at(x, n));
  }
  for (std::size_t y = n; y > 0; --y)
  {
    boundary.push_back(at(0, y));
  }
  std::vector<Ids> squares;
  for (std::size_t y = 0; y < n; ++y)
  {
    for (std::size_t x = 0; x < n; ++x)
    {
      squares.push_back({ at(x, y), at(x + 1, y), at(x + 1, y + 1), at(x, y + 1) });
    }
  }
  auto check = [&](const std::vector<Ids>& parts, unsigned threads) {
    return ags::CheckPartition(points, { boundary }, parts, ags::OverlapTest::WhereUnproven, {}, threads);
  };
  // A clockwise part late in the list, found by another thread than the first; then, before
  // it, a part on top of its predecessor, found only when the edges are matched.
  std::vector<Ids> clockwise = squares;
  std::reverse(clockwise[20000].begin(), clockwise[20000].end());
  std::vector<Ids> twice = clockwise;
  twice[3000] = twice[2999];
  for (const unsigned threads : { 1u, 2u, 3u })
  {
    EXPECT_EQ(check(squares, threads), "") << threads << " threads";
    EXPECT_EQ(check(clockwise, threads), "virtual face 20000 is not a counter-clockwise polygon of positive area")
      << threads << " threads";
    const std::string problem = check(twice, threads);
    EXPECT_EQ(problem.rfind("virtual face 3000 walks its edge", 0), 0u) << threads << " threads: " << problem;
  }
}

} // namespace
