// SPDX-License-Identifier: GPL-3.0-or-later
// Stage 3's BuildVirtualFaces (paper 6): virtual edges split where they cross, with crossings
// told apart relative to the face's own size wherever the face lies; the same faces on any
// number of threads, and the same error.
#include "CoreTestShapes.h"
#include "DiagramGraph.h"
#include "NotchDiagram.h"
#include "PartitionCheck.h"
#include "Skyline.h"
#include "VirtualTopology.h"

#include <gtest/gtest.h>

#include <cstddef>
#include <string>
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

/// The notch diagram of a skyline with enough vertices (some 90,000) for the walk's passes
/// to take two threads.
ags::DiagramGraph LargeSkylineGraph()
{
  constexpr double ElementSize = 5.0;
  const auto marked = agstest::Mark({ agstest::Loop(ags::bench::Skyline(70000)) }, ElementSize);
  ags::NotchDiagramOptions options;
  options.elementSize = ElementSize;
  return ags::BuildDiagramGraph(ags::BuildNotchDiagram(marked.faces.at(0), options), ElementSize);
}

TEST(BuildVirtualFaces, TheFacesAreTheSameOnAnyNumberOfThreads)
{
  const ags::DiagramGraph graph = LargeSkylineGraph();
  const auto walk = [&](unsigned threads) {
    return ags::BuildVirtualFaces(
      graph.Positions(), graph.loops, graph.VirtualEdges(), 30.0, 5.0, {}, {}, {}, threads);
  };
  const ags::VirtualTopologyResult single = walk(1);
  ASSERT_GT(single.points.size(), 80000u);
  for (const unsigned threads : { 2u, 3u })
  {
    const ags::VirtualTopologyResult parallel = walk(threads);
    ASSERT_EQ(parallel.faces.size(), single.faces.size()) << threads << " threads";
    EXPECT_EQ(parallel.interiorVertexCount, single.interiorVertexCount);
    for (std::size_t f = 0; f < single.faces.size(); ++f)
    {
      const ags::VirtualFace& a = single.faces[f];
      const ags::VirtualFace& b = parallel.faces[f];
      ASSERT_EQ(a.vertices, b.vertices) << threads << " threads, face " << f;
      EXPECT_EQ(a.area, b.area) << f;
      EXPECT_EQ(a.logicalSides, b.logicalSides) << f;
      EXPECT_EQ(a.convex, b.convex) << f;
      EXPECT_EQ(a.maxInteriorAngle, b.maxInteriorAngle) << f;
    }
  }
}

TEST(BuildVirtualFaces, ReportsTheSameWalkErrorOnAnyNumberOfThreads)
{
  // The face above with a chord between two of its boundary points far apart, which leaves
  // the face: the walk fails, with the same error whether the faces' angles are found
  // beside it or after it.
  const ags::DiagramGraph graph = LargeSkylineGraph();
  std::vector<std::vector<std::size_t>> virtualEdges = graph.VirtualEdges();
  const std::vector<std::size_t>& loop = graph.loops.at(0);
  virtualEdges.push_back({ loop[10], loop[loop.size() / 2] });
  const auto walkError = [&](unsigned threads) -> std::string {
    try
    {
      ags::BuildVirtualFaces(graph.Positions(), graph.loops, virtualEdges, 30.0, 5.0, {}, {}, {}, threads);
    }
    catch (const ags::InputError& error)
    {
      return error.what();
    }
    return "";
  };
  const std::string single = walkError(1);
  EXPECT_NE(single.find("virtual"), std::string::npos) << single;
  for (const unsigned threads : { 2u, 3u })
  {
    EXPECT_EQ(walkError(threads), single) << threads << " threads";
  }
}

} // namespace
