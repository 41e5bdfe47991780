// SPDX-License-Identifier: GPL-3.0-or-later
// ColorNeighbours: the colours of virtual faces that share an edge differ, few colours do
// for many faces, and the colours follow the neighbours, not the point ids.
#include "CoreTestShapes.h"
#include "DiagramGraph.h"
#include "FaceColoring.h"
#include "NotchDiagram.h"
#include "Skyline.h"
#include "Staircase.h"
#include "VirtualTopology.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace
{
using agstest::Loop;
using agstest::Loops;
using agstest::Mark;
using Polygons = std::vector<std::vector<std::size_t>>;

/// Stages 1–3 in the core, as the filters chain them: the virtual faces of a face.
Polygons VirtualFaces(const std::vector<ags::InputLoop>& loops, double elementSize)
{
  const ags::ConcavityResult marked = Mark(loops, elementSize);
  EXPECT_EQ(marked.faces.size(), 1u);
  ags::NotchDiagramOptions options;
  options.elementSize = elementSize;
  const ags::DiagramGraph graph =
    ags::BuildDiagramGraph(ags::BuildNotchDiagram(marked.faces.at(0), options), elementSize);
  const ags::VirtualTopologyResult topology = ags::BuildVirtualFaces(graph.Positions(), graph.loops,
    graph.VirtualEdges(), ags::ConcavityOptions{}.featureAngle, options.splitAngleTolerance);
  Polygons parts;
  for (const ags::VirtualFace& part : topology.faces)
  {
    parts.push_back(part.vertices);
  }
  return parts;
}

/// "" when every polygon has a colour >= 0 and no two sharing an edge have the same one;
/// else which two do.
std::string ClashingNeighbours(const Polygons& polygons, const std::vector<int>& colors)
{
  if (colors.size() != polygons.size())
  {
    return "one colour per polygon expected";
  }
  std::map<std::pair<std::size_t, std::size_t>, std::set<std::size_t>> polygonsOfEdge;
  for (std::size_t p = 0; p < polygons.size(); ++p)
  {
    if (colors[p] < 0)
    {
      return "polygon " + std::to_string(p) + " has no colour";
    }
    for (std::size_t k = 0; k < polygons[p].size(); ++k)
    {
      const std::size_t a = polygons[p][k];
      const std::size_t b = polygons[p][(k + 1) % polygons[p].size()];
      polygonsOfEdge[{ std::min(a, b), std::max(a, b) }].insert(p);
    }
  }
  for (const auto& [edge, sharing] : polygonsOfEdge)
  {
    for (std::size_t p : sharing)
    {
      for (std::size_t q : sharing)
      {
        if (p < q && colors[p] == colors[q])
        {
          return "polygons " + std::to_string(p) + " and " + std::to_string(q) + " share an edge and colour " +
            std::to_string(colors[p]);
        }
      }
    }
  }
  return "";
}

int ColorCount(const std::vector<int>& colors)
{
  return colors.empty() ? 0 : *std::max_element(colors.begin(), colors.end()) + 1;
}

TEST(ColorNeighbours, AGridOfSquaresTakesTwoColours)
{
  // 10 x 10 unit squares on a lattice of points: smallest-last order finds the
  // chequerboard.
  Polygons squares;
  const auto id = [](std::size_t i, std::size_t j) { return 11 * j + i; };
  for (std::size_t j = 0; j < 10; ++j)
  {
    for (std::size_t i = 0; i < 10; ++i)
    {
      squares.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1) });
    }
  }
  const std::vector<int> colors = ags::ColorNeighbours(squares);
  EXPECT_EQ(ClashingNeighbours(squares, colors), "");
  EXPECT_EQ(ColorCount(colors), 2);
}

TEST(ColorNeighbours, AWheelNeedsFourColoursAndGetsThem)
{
  // A heptagon 0..6 ringed by seven quads, each sharing an edge with the heptagon and one
  // with each of its two neighbours in the ring: an odd ring round a hub needs four colours.
  Polygons wheel{ { 0, 1, 2, 3, 4, 5, 6 } };
  for (std::size_t k = 0; k < 7; ++k)
  {
    wheel.push_back({ k, 7 + k, 7 + (k + 1) % 7, (k + 1) % 7 });
  }
  const std::vector<int> colors = ags::ColorNeighbours(wheel);
  EXPECT_EQ(ClashingNeighbours(wheel, colors), "");
  EXPECT_EQ(ColorCount(colors), 4);
}

TEST(ColorNeighbours, APolygonWalkingABridgeBothWaysIsNoNeighbourOfItself)
{
  // A square 0-1-2-3 round the hole 4-7-6-5, joined by the bridge 2-6 that the square's
  // polygon walks both ways, and a square beside it on its edge 2-3: two colours.
  const Polygons polygons{ { 0, 1, 2, 6, 7, 4, 5, 6, 2, 3 }, { 3, 2, 8, 9 } };
  const std::vector<int> colors = ags::ColorNeighbours(polygons);
  EXPECT_EQ(ClashingNeighbours(polygons, colors), "");
  EXPECT_EQ(ColorCount(colors), 2);
}

TEST(ColorNeighbours, TheColoursDependOnTheNeighboursNotOnThePointIds)
{
  const Polygons polygons = VirtualFaces({ Loop(ags::bench::Skyline(400, 3)) }, 1.0);
  Polygons renumbered = polygons;
  std::size_t largest = 0;
  for (const auto& polygon : polygons)
  {
    largest = std::max(largest, *std::max_element(polygon.begin(), polygon.end()));
  }
  for (auto& polygon : renumbered)
  {
    for (std::size_t& id : polygon)
    {
      id = largest - id; // reversed ids: the edges sort in another order
    }
  }
  EXPECT_EQ(ags::ColorNeighbours(polygons), ags::ColorNeighbours(renumbered));
}

struct ShapeCase
{
  std::string name;
  std::vector<ags::InputLoop> loops;
  double elementSize;
};

std::vector<ShapeCase> Shapes()
{
  return { { "L", { Loop(agstest::LShape()) }, 5.0 }, { "T", { Loop(agstest::TShape()) }, 5.0 },
    { "plate with slots", Loops(agstest::PlateWithSlots()), 5.0 },
    { "staircase of 200 steps", { Loop(ags::bench::Staircase(200)) }, 10.0 },
    { "skyline of 10^4 vertices", { Loop(ags::bench::Skyline(10000)) }, 1.0 },
    { "skyline of 10^4 vertices, seed 2", { Loop(ags::bench::Skyline(10000, 2)) }, 10.0 } };
}

TEST(ColorNeighbours, VirtualFacesOfShapesGetFewColoursNeighboursDiffering)
{
  for (const ShapeCase& shape : Shapes())
  {
    const Polygons parts = VirtualFaces(shape.loops, shape.elementSize);
    const std::vector<int> colors = ags::ColorNeighbours(parts);
    EXPECT_EQ(ClashingNeighbours(parts, colors), "") << shape.name;
    EXPECT_LE(ColorCount(colors), 6) << shape.name << ": " << parts.size() << " virtual faces";
    EXPECT_GE(ColorCount(colors), parts.size() > 1 ? 2 : 1) << shape.name;
  }
}

} // namespace
