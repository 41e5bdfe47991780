// SPDX-License-Identifier: GPL-3.0-or-later
// Stage 3's BuildVirtualFaces (paper 6): virtual edges split where they cross, with crossings
// told apart relative to the face's own size wherever the face lies.
#include "PartitionCheck.h"
#include "VirtualTopology.h"

#include <gtest/gtest.h>

#include <cstddef>
#include <vector>

namespace
{
using ags::Point2;

/// A square of side `size` with its low corner at `corner`, cut by two lines across it
/// 3 % of its side apart and one line crossing both: two crossings, and six rectangles, of
/// which maximality merges neighbours into three virtual faces.
struct CrossedSquare
{
  std::vector<Point2> points;
  std::vector<std::vector<std::size_t>> loops;
  std::vector<std::vector<std::size_t>> virtualEdges;

  CrossedSquare(Point2 corner, double size)
  {
    const std::vector<Point2> unit{ { 0, 0 }, { 0.49, 0 }, { 0.52, 0 }, { 1, 0 }, { 1, 0.5 }, { 1, 1 },
      { 0.52, 1 }, { 0.49, 1 }, { 0, 1 }, { 0, 0.5 } };
    for (const Point2& p : unit)
    {
      this->points.push_back(corner + size * p);
    }
    this->loops = { { 0, 1, 2, 3, 4, 5, 6, 7, 8, 9 } };
    this->virtualEdges = { { 1, 7 }, { 2, 6 }, { 9, 4 } };
  }
};

TEST(BuildVirtualFaces, TellsCrossingsApartRelativeToTheFaceNotToTheOrigin)
{
  for (const auto& [corner, size] : { std::pair<Point2, double>{ { 0, 0 }, 1.0 },
         { { 1e6, 1e6 }, 1e-3 }, { { -3e7, 2e5 }, 1e-2 } })
  {
    const CrossedSquare square(corner, size);
    const ags::VirtualTopologyResult result =
      ags::BuildVirtualFaces(square.points, square.loops, square.virtualEdges, 30.0, 5.0);
    EXPECT_EQ(result.interiorVertexCount, 2u) << "a square of " << size << " at " << corner.x;
    EXPECT_EQ(result.faces.size(), 3u) << "a square of " << size << " at " << corner.x;
    std::vector<std::vector<std::size_t>> parts;
    for (const ags::VirtualFace& face : result.faces)
    {
      parts.push_back(face.vertices);
    }
    EXPECT_EQ(ags::CheckPartition(result.points, square.loops, parts, ags::OverlapTest::EveryPair), "")
      << "a square of " << size << " at " << corner.x;
  }
}

} // namespace
