// SPDX-License-Identifier: GPL-3.0-or-later
// SplitSmoothHoles (paper 5.5, Fig. 12): rays from a smooth hole's centroid along the face's
// principal directions, through the hole's nodes where its polygon has a vertex on an axis.
#include "CoreTestShapes.h"
#include "Concavity.h"
#include "Faces.h"
#include "LoopBridging.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>

namespace
{
using namespace agstest;
using ags::Point2;

/// The reported plate: 40 x 40 with a 24-gon hole of radius 5 at (20.1, 20.3), its first
/// vertex on the plate's axis, all turned by 0.3 rad.
ags::MarkedFace TurnedPlate(int sides, double turn, double elementSize)
{
  auto turned = [turn](Outline outline) {
    for (Point2& p : outline)
    {
      p = { std::cos(turn) * p.x - std::sin(turn) * p.y, std::sin(turn) * p.x + std::cos(turn) * p.y };
    }
    return outline;
  };
  return Mark(Loops({ turned(Rectangle(0, 0, 40, 40)), turned(Circle({ 20.1, 20.3 }, 5.0, sides)) }),
    elementSize)
    .faces.at(0);
}

TEST(SmoothHoleSplits, RaysThroughNodesMarkThoseNodesAndLeaveNoSliver)
{
  for (int sides : { 16, 24, 64 })
  {
    for (double turn : { 0.01, 0.3, 1.5 })
    {
      for (double elementSize : { 1.0, 0.5 })
      {
        ags::MarkedFace face = TurnedPlate(sides, turn, elementSize);
        const std::size_t before = face.loops[1].nodes.size();
        ags::SplitSmoothHoles(face, 4);
        const auto& nodes = face.loops[1].nodes;
        const Point2 axis{ std::cos(turn), std::sin(turn) };
        std::size_t splits = 0;
        for (std::size_t i = 0; i < nodes.size(); ++i)
        {
          const double gap = ags::Length(nodes[(i + 1) % nodes.size()].position - nodes[i].position);
          EXPECT_GT(gap, 1e-3 * 0.7 * elementSize) << sides << "-gon, turn " << turn << ", node " << i;
          if (nodes[i].kind != ags::VertexKind::VirtualReflex)
          {
            continue;
          }
          ++splits;
          // On one of the principal axes through the hole's centre, or on a node within 1 %
          // of the node spacing of it.
          const Point2 d = nodes[i].position - Point2{ 20.1 * axis.x - 20.3 * axis.y, 20.1 * axis.y + 20.3 * axis.x };
          EXPECT_LT(std::min(std::fabs(ags::Cross(axis, d)), std::fabs(ags::Dot(axis, d))), 0.01 * 0.7 * elementSize)
            << sides << "-gon, turn " << turn << ", node " << i;
        }
        EXPECT_EQ(splits, 4u) << sides << "-gon, turn " << turn << ", ElementSize " << elementSize;
        EXPECT_LE(nodes.size(), before + 4);
      }
    }
  }
}

TEST(SmoothHoleSplits, AHoleOfCornersNoneOfThemReflexIsSplitAndKeepsItsCorners)
{
  // A 16-gon's corners turn by 22.5°: corners past a FeatureAngle of 15°, not reflex.
  ags::ConcavityOptions options;
  options.elementSize = 1.0;
  options.featureAngle = 15.0;
  ags::MarkedFace face = ags::MarkConcavity(
    ags::BuildFaces(Loops({ Rectangle(0, 0, 40, 40), Circle({ 20.1, 20.3 }, 5.0, 16) }), false), options)
                           .faces.at(0);
  ASSERT_EQ(CountKind(face.loops[1], ags::VertexKind::Corner), 16u);
  ASSERT_EQ(CountKind(face.loops[1], ags::VertexKind::Reflex), 0u);
  ASSERT_EQ(CountKind(face.loops[1], ags::VertexKind::VirtualReflex), 0u);
  ags::SplitSmoothHoles(face, 4);
  EXPECT_EQ(CountKind(face.loops[1], ags::VertexKind::VirtualReflex), 4u);
  // Splits that land on a corner take its place; the other corners stay.
  EXPECT_GE(CountKind(face.loops[1], ags::VertexKind::Corner), 12u);
}

TEST(SmoothHoleSplits, AHoleWithAReflexCornerIsLeftToItsSplitLines)
{
  ags::MarkedFace face = Mark(Loops({ Rectangle(0, 0, 40, 40), Rectangle(15, 15, 25, 25) }), 1.0).faces.at(0);
  const std::vector<ags::VertexKind> before = Kinds(face.loops[1]);
  ags::SplitSmoothHoles(face, 4);
  EXPECT_EQ(Kinds(face.loops[1]), before);
}

} // namespace
