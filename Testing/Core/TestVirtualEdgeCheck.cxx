// SPDX-License-Identifier: GPL-3.0-or-later
// Stage 3's check of hand-fed diagrams: a virtual edge must run inside the face. Lines that
// cross the boundary, run outside it between two of its points, or run along it are named.
#include "InputError.h"
#include "VirtualEdgeCheck.h"

#include <gtest/gtest.h>

#include <cstddef>
#include <string>
#include <vector>

namespace
{
using ags::Point2;
using Ids = std::vector<std::size_t>;

/// The L (0,0),(60,0),(60,20),(20,20),(20,50),(0,50) with the points (40,0) and (20,35) on
/// its edges, (10,50) on its top and (0,20) on its left side.
const std::vector<Point2> Points{ { 0, 0 }, { 40, 0 }, { 60, 0 }, { 60, 20 }, { 20, 20 }, { 20, 35 },
  { 20, 50 }, { 10, 50 }, { 0, 50 }, { 0, 20 } };
const std::vector<Ids> Loops{ { 0, 1, 2, 3, 4, 5, 6, 7, 8, 9 } };

std::string Problem(const Ids& edge)
{
  try
  {
    ags::CheckVirtualEdgesInside(Points, Loops, { edge }, [](std::size_t) { return std::string("the test line"); });
  }
  catch (const ags::InputError& error)
  {
    return error.what();
  }
  return "";
}

TEST(CheckVirtualEdgesInside, AcceptsLinesInsideTheFace)
{
  EXPECT_EQ(Problem({ 4, 1 }), ""); // from the reflex corner down
  EXPECT_EQ(Problem({ 4, 9 }), ""); // across to the left side
  EXPECT_EQ(Problem({ 4, 2 }), ""); // to the far bottom corner
}

TEST(CheckVirtualEdgesInside, NamesALineThroughABoundaryVertex)
{
  // (0,20) to (60,20) passes through the reflex corner (20,20), and from (60,20) it runs
  // along the edge to it.
  EXPECT_NE(Problem({ 9, 3 }).find("leaves the face"), std::string::npos);
}

TEST(CheckVirtualEdgesInside, NamesALineThatCrossesTheBoundary)
{
  const std::string problem = Problem({ 1, 7 }); // (40,0) to (10,50) crosses x = 20
  EXPECT_NE(problem.find("the test line leaves the face"), std::string::npos) << problem;
  EXPECT_NE(problem.find("crosses or touches the boundary"), std::string::npos) << problem;
}

TEST(CheckVirtualEdgesInside, NamesALineOutsideTheFaceBetweenTwoOfItsPoints)
{
  const std::string problem = Problem({ 3, 6 }); // (60,20) to (20,50), over the missing square
  EXPECT_NE(problem.find("leaves the face"), std::string::npos) << problem;
  EXPECT_NE(problem.find("(60, 20)"), std::string::npos) << problem;
}

TEST(CheckVirtualEdgesInside, NamesALineAlongTheBoundary)
{
  EXPECT_NE(Problem({ 0, 1 }).find("along its edge"), std::string::npos);
}

} // namespace
