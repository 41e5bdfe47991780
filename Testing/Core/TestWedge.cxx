// SPDX-License-Identifier: GPL-3.0-or-later
// Exact wedge tests at a vertex: convex, reflex and straight angles, and the full turn of a
// spike, with rays on the wedge's sides outside it.
#include "Wedge.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <vector>

namespace
{
using ags::InsideWedge;
using ags::Point2;

constexpr Point2 O{ 0, 0 };
constexpr Point2 East{ 1, 0 };
constexpr Point2 North{ 0, 1 };
constexpr Point2 West{ -1, 0 };
constexpr Point2 South{ 0, -1 };
constexpr Point2 NorthEast{ 1, 1 };
constexpr Point2 SouthWest{ -1, -1 };

TEST(InsideWedge, AConvexAngleHoldsOnlyWhatLiesStrictlyBetweenItsSides)
{
  EXPECT_TRUE(InsideWedge(O, East, North, NorthEast));
  EXPECT_FALSE(InsideWedge(O, East, North, SouthWest));
  EXPECT_FALSE(InsideWedge(O, East, North, { 2, 0 })); // on a side
  EXPECT_FALSE(InsideWedge(O, East, North, { 0, 3 }));
}

TEST(InsideWedge, AReflexAngleHoldsAllButTheConvexRest)
{
  // From East counter-clockwise to South: 270 degrees.
  EXPECT_TRUE(InsideWedge(O, East, South, West));
  EXPECT_TRUE(InsideWedge(O, East, South, NorthEast));
  EXPECT_FALSE(InsideWedge(O, East, South, { 1, -1 }));
  EXPECT_FALSE(InsideWedge(O, East, South, { 0, -2 }));
}

TEST(InsideWedge, AStraightAngleIsTheLeftHalfPlaneAndASpikeAllButItsRay)
{
  EXPECT_TRUE(InsideWedge(O, East, West, North));
  EXPECT_FALSE(InsideWedge(O, East, West, South));
  EXPECT_FALSE(InsideWedge(O, East, West, { 5, 0 }));
  EXPECT_TRUE(InsideWedge(O, East, { 2, 0 }, West));
  EXPECT_FALSE(InsideWedge(O, East, { 2, 0 }, { 3, 0 }));
}

TEST(WedgesOverlap, WhenTheyShareTheirFirstRayOrOneStartsInsideTheOther)
{
  EXPECT_TRUE(ags::WedgesOverlap(O, East, North, East, NorthEast));
  EXPECT_TRUE(ags::WedgesOverlap(O, East, North, NorthEast, West));
  // Neighbours across the ray to North.
  EXPECT_FALSE(ags::WedgesOverlap(O, East, North, North, West));
}

TEST(CounterClockwiseBefore, OrdersDirectionsFromEastRoundExactly)
{
  const std::vector<Point2> ordered{ East, NorthEast, North, West, SouthWest, South, { 1, -1 } };
  for (std::size_t i = 0; i < ordered.size(); ++i)
  {
    for (std::size_t j = 0; j < ordered.size(); ++j)
    {
      EXPECT_EQ(ags::CounterClockwiseBefore(O, ordered[i], ordered[j]), i < j) << i << " " << j;
    }
  }
  // Two directions one rounding unit apart keep their order about a far apex.
  const Point2 apex{ 1e8, 1e8 };
  const Point2 a{ 1e8 + 1.0, std::nextafter(1e8, 2e8) };
  const Point2 b{ 1e8 + 1.0, std::nextafter(a.y, 2e8) };
  EXPECT_TRUE(ags::CounterClockwiseBefore(apex, a, b));
  EXPECT_FALSE(ags::CounterClockwiseBefore(apex, b, a));
}

} // namespace
