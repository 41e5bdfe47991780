// SPDX-License-Identifier: GPL-3.0-or-later
// The split lines beside boundary points that stage 4 moved onto the input boundary
// (BendSharedSegmentsBesideMovedPoints).
#include "MovedBoundary.h"

#include <gtest/gtest.h>

#include <vector>

namespace
{

using ags::Point2;

/// Two faces sharing the segment from point 1 to point 2 (x = 1); the left one's boundary
/// reaches towards it at point 6, (0.9, 1).
struct TwoFacesBesideASpike
{
  std::vector<Point2> points{ { 0, 0 }, { 1, 0 }, { 1, 2 }, { 0, 2 }, { 2, 0 }, { 2, 2 }, { 0.9, 1 } };
  std::vector<std::vector<std::size_t>> cycles{ { 0, 1, 2, 3, 6 }, { 1, 4, 5, 2 } };

  /// Point 6 moved to `to`; the bends added.
  std::size_t MoveSpikeTo(Point2 to)
  {
    const Point2 from = this->points[6];
    this->points[6] = to;
    return ags::BendSharedSegmentsBesideMovedPoints(this->points, this->cycles, { { 6, from } });
  }
};

TEST(BendSharedSegmentsBesideMovedPoints, APointMovedAcrossASplitLineBendsItByAsMuch)
{
  TwoFacesBesideASpike faces;
  ASSERT_EQ(faces.MoveSpikeTo({ 1.05, 1 }), 1u);
  ASSERT_EQ(faces.points.size(), 8u);
  EXPECT_NEAR(faces.points[7].x, 1.15, 1e-12);
  EXPECT_NEAR(faces.points[7].y, 1.0, 1e-12);
  // Both faces walk the bent line through the new point, each its own way.
  EXPECT_EQ(faces.cycles[0], (std::vector<std::size_t>{ 0, 1, 7, 2, 3, 6 }));
  EXPECT_EQ(faces.cycles[1], (std::vector<std::size_t>{ 1, 4, 5, 2, 7 }));
}

TEST(BendSharedSegmentsBesideMovedPoints, APointMovedNearerThanItsMoveBendsTheLine)
{
  TwoFacesBesideASpike faces;
  EXPECT_EQ(faces.MoveSpikeTo({ 0.96, 1 }), 1u); // 0.04 from the line after a move of 0.06
}

TEST(BendSharedSegmentsBesideMovedPoints, APointMovedAwayOrNotNearBendsNothing)
{
  for (const Point2 to : { Point2{ 0.8, 1 }, Point2{ 0.9, 1.05 }, Point2{ 0.92, 1 } })
  {
    TwoFacesBesideASpike faces;
    EXPECT_EQ(faces.MoveSpikeTo(to), 0u) << to.x << ", " << to.y;
    EXPECT_EQ(faces.points.size(), 7u);
    EXPECT_EQ(faces.cycles[1], (std::vector<std::size_t>{ 1, 4, 5, 2 }));
  }
}

TEST(BendSharedSegmentsBesideMovedPoints, APointBesideTheLinesEndBendsNothing)
{
  // Its foot lies within its move of the segment's end (1, 2): the line's end, a vertex,
  // is the boundary's own there.
  TwoFacesBesideASpike faces;
  faces.points[6] = { 0.9, 1.95 };
  EXPECT_EQ(faces.MoveSpikeTo({ 1.05, 1.95 }), 0u);
}

} // namespace
