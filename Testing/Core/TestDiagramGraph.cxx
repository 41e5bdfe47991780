// SPDX-License-Identifier: GPL-3.0-or-later
// The notch diagram as stage 3 takes it (BuildDiagramGraph): pair vertices inserted in the
// loops, lines ending on earlier lines through shared interior vertices, bridges
// discretized at the element size. vtkNotchDiagramBuilder writes this graph and the fuzz
// target partitions it.
#include "DiagramGraph.h"

#include <gtest/gtest.h>

#include <cstddef>
#include <utility>
#include <vector>

namespace
{
using ags::DiagramGraph;
using ags::DiagramPoint;
using ags::LoopPlace;
using ags::MarkedLoop;
using ags::NotchDiagram;
using ags::Point2;
using ags::SplitLine;
using ags::VertexKind;

MarkedLoop Loop(const std::vector<std::pair<Point2, VertexKind>>& nodes, bool isHole)
{
  MarkedLoop loop;
  loop.isHole = isHole;
  for (const auto& [position, kind] : nodes)
  {
    loop.nodes.push_back({ position, kind, kind == VertexKind::Reflex ? 270.0 : 90.0 });
  }
  return loop;
}

/// The L (0,0), (6,0) plain, (12,0), (12,4), (4,4) reflex, (4,10), (0,10).
NotchDiagram LDiagram()
{
  NotchDiagram diagram;
  diagram.face.loops.push_back(Loop({ { { 0, 0 }, VertexKind::Corner }, { { 6, 0 }, VertexKind::Boundary },
                                      { { 12, 0 }, VertexKind::Corner }, { { 12, 4 }, VertexKind::Corner },
                                      { { 4, 4 }, VertexKind::Reflex }, { { 4, 10 }, VertexKind::Corner },
                                      { { 0, 10 }, VertexKind::Corner } },
    false));
  return diagram;
}

TEST(DiagramGraph, APairVertexInsideASegmentIsInsertedThereOnceForTheLinesEndingThere)
{
  NotchDiagram diagram = LDiagram();
  const LoopPlace reflex{ 0, 4, 0.0 };
  const LoopPlace inside{ 0, 0, 4.0 / 6.0 };
  diagram.splitLines.push_back(SplitLine{ reflex, inside, { 4, 4 }, { 4, 0 } });
  diagram.splitLines.push_back(SplitLine{ reflex, inside, { 4, 4 }, { 4, 0 } });
  const DiagramGraph graph = ags::BuildDiagramGraph(diagram, 1.0);
  ASSERT_EQ(graph.points.size(), 8u);
  EXPECT_EQ(graph.loops[0], (std::vector<std::size_t>{ 0, 1, 2, 3, 4, 5, 6, 7 }));
  const DiagramPoint& pair = graph.points[1];
  EXPECT_EQ(pair.kind, VertexKind::Pair);
  EXPECT_EQ(pair.interiorAngle, 180.0);
  EXPECT_TRUE(pair.place == inside);
  EXPECT_DOUBLE_EQ(pair.position.x, 4.0);
  EXPECT_EQ(pair.position.y, 0.0);
  EXPECT_EQ(graph.nodePoints[0][1], 2u); // the plain node after it
  EXPECT_EQ(graph.splitLines, (std::vector<std::vector<std::size_t>>{ { 5, 1 }, { 5, 1 } }));
  EXPECT_EQ(graph.Vertices(), (std::vector<bool>{ true, true, false, true, true, true, true, true }));
}

TEST(DiagramGraph, ALineEndingOnAPlainNodeMakesItAPairVertex)
{
  NotchDiagram diagram = LDiagram();
  diagram.splitLines.push_back(SplitLine{ { 0, 4, 0.0 }, { 0, 1, 0.0 }, { 4, 4 }, { 6, 0 } });
  const DiagramGraph graph = ags::BuildDiagramGraph(diagram, 1.0);
  ASSERT_EQ(graph.points.size(), 7u);
  EXPECT_EQ(graph.points[1].kind, VertexKind::Pair);
  EXPECT_EQ(graph.points[1].interiorAngle, 90.0); // the node's own
  EXPECT_EQ(graph.splitLines, (std::vector<std::vector<std::size_t>>{ { 4, 1 } }));
}

TEST(DiagramGraph, LinesEndingOnOnePointOfAnEarlierLineShareItsInteriorVertex)
{
  NotchDiagram diagram = LDiagram();
  // The dent diagram's two extensions at (4,4), and two lines that end on the first one
  // at x = 2 (1e-12 apart: rounding) and one at x = 1.
  diagram.splitLines.push_back(SplitLine{ { 0, 4, 0.0 }, { 0, 6, 0.6 }, { 4, 4 }, { 0, 4 } });
  diagram.splitLines.push_back(SplitLine{ { 0, 4, 0.0 }, { 0, 0, 4.0 / 6.0 }, { 4, 4 }, { 4, 0 } });
  for (const double x : { 2.0, 1.0, 2.0 + 1e-12 })
  {
    SplitLine onFirst{ { 0, 5, 0.0 }, {}, { 4, 10 }, { x, 4 } };
    onFirst.endsOnLine = 0;
    diagram.splitLines.push_back(onFirst);
  }
  const DiagramGraph graph = ags::BuildDiagramGraph(diagram, 1.0);
  ASSERT_EQ(graph.points.size(), 11u); // 7 nodes, 2 pair vertices, 2 interior vertices
  EXPECT_EQ(graph.points[9].kind, VertexKind::Interior);
  EXPECT_EQ(graph.points[9].interiorAngle, 360.0);
  EXPECT_FALSE(graph.points[9].OnLoop());
  // The first line runs from (4,4) through x = 2 then x = 1 to (0,4).
  EXPECT_EQ(graph.splitLines[0], (std::vector<std::size_t>{ 5, 9, 10, 8 }));
  EXPECT_EQ(graph.splitLines[2], (std::vector<std::size_t>{ 6, 9 }));
  EXPECT_EQ(graph.splitLines[4], (std::vector<std::size_t>{ 6, 9 }));
  EXPECT_EQ(graph.VirtualEdges().size(), 5u);
}

TEST(DiagramGraph, ABridgeIsDiscretizedAtTheElementSizeBetweenTwoBridgeEnds)
{
  NotchDiagram diagram;
  diagram.face.loops.push_back(Loop({ { { 0, 0 }, VertexKind::Corner }, { { 10, 0 }, VertexKind::Corner },
                                      { { 10, 10 }, VertexKind::Corner }, { { 0, 10 }, VertexKind::Corner } },
    false));
  diagram.face.loops.push_back(Loop({ { { 4, 4 }, VertexKind::Reflex }, { { 4, 6 }, VertexKind::Reflex },
                                      { { 6, 6 }, VertexKind::Reflex }, { { 6, 4 }, VertexKind::Reflex } },
    true));
  diagram.bridges.push_back(SplitLine{ { 1, 0, 0.0 }, { 0, 0, 0.0 }, { 4, 4 }, { 0, 0 } });
  const DiagramGraph graph = ags::BuildDiagramGraph(diagram, 2.5); // 5.66 long: 3 pieces
  ASSERT_EQ(graph.points.size(), 10u);
  EXPECT_EQ(graph.bridges, (std::vector<std::vector<std::size_t>>{ { 4, 8, 9, 0 } }));
  EXPECT_EQ(graph.points[0].kind, VertexKind::Bridge);
  EXPECT_EQ(graph.points[4].kind, VertexKind::Bridge);
  EXPECT_EQ(graph.points[8].kind, VertexKind::Boundary);
  EXPECT_FALSE(graph.points[8].OnLoop());
  EXPECT_NEAR(graph.points[8].position.x, 4.0 - 4.0 / 3.0, 1e-12);
  EXPECT_EQ(graph.VirtualEdges(), graph.bridges);
  EXPECT_FALSE(graph.Vertices()[9]);
}

} // namespace
