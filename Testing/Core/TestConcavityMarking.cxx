// SPDX-License-Identifier: GPL-3.0-or-later
// Stage 1 (paper 5.1, 5.2): reflex corners by eqn (3) and virtual reflex vertices on bends.
#include "CoreTestShapes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace
{
using namespace agstest;
using ags::BoundaryNode;
using ags::MarkedFace;
using ags::MarkedLoop;
using ags::VertexKind;

constexpr double AngleTolerance = 1e-9; // degrees, for angles between straight edges
constexpr double PositionTolerance = 1e-9;

/// Largest and smallest interior angle over the loop's nodes.
std::pair<double, double> AngleRange(const MarkedLoop& loop)
{
  const auto range = std::minmax_element(loop.nodes.begin(), loop.nodes.end(),
    [](const BoundaryNode& a, const BoundaryNode& b) { return a.interiorAngle < b.interiorAngle; });
  return { range.first->interiorAngle, range.second->interiorAngle };
}

/// A plate [0,100] x [0,60] with a circular hole of the given radius at (50,30).
std::vector<ags::InputLoop> PlateWithCircularHole(double radius)
{
  return Loops({ Rectangle(0, 0, 100, 60), Circle({ 50, 30 }, radius, 48) });
}

/// (0,0),(40,0),(40,30),(20,10),(0,10): one reflex corner of 225 degrees at (20,10).
Outline ShapeWithA225DegreeCorner()
{
  return { { 0, 0 }, { 40, 0 }, { 40, 30 }, { 20, 10 }, { 0, 10 } };
}

/// A disc of radius 30 (360 samples, no corners) with a smooth concave dent 12 deep whose
/// bottom (18, 0) is the outline's point `start`.
Outline DentedDisc(int start)
{
  constexpr int Samples = 360;
  Outline outline;
  for (int i = 0; i < Samples; ++i)
  {
    const double fromDent = 2.0 * ags::Pi * ((i + Samples - start) % Samples) / Samples;
    const double signedFromDent = fromDent > ags::Pi ? fromDent - 2.0 * ags::Pi : fromDent;
    const double radius = 30.0 - 12.0 * std::exp(-std::pow(signedFromDent / 0.35, 2));
    outline.push_back({ radius * std::cos(fromDent), radius * std::sin(fromDent) });
  }
  return outline;
}

TEST(LShapeConcavity, HasOneReflexCornerOf270DegreesAtTheInnerCorner)
{
  const ags::ConcavityResult result = Mark({ Loop(LShape()) }, 5.0);
  ASSERT_EQ(result.faces.size(), 1u);
  const MarkedFace& face = result.faces[0];

  const std::vector<BoundaryNode> reflex = NodesOfKind(face, VertexKind::Reflex);
  ASSERT_EQ(reflex.size(), 1u);
  EXPECT_LT(Distance(InSpace(face, reflex[0]), { 20, 20, 0 }), PositionTolerance);
  EXPECT_NEAR(reflex[0].interiorAngle, 270.0, AngleTolerance);

  EXPECT_EQ(result.reflexCornerCount, 1u);
  EXPECT_EQ(result.virtualReflexCount, 0u);
  EXPECT_EQ(result.ReflexCount(), 1u);
}

TEST(LShapeConcavity, HasFiveConvexCornersOf90Degrees)
{
  const ags::ConcavityResult result = Mark({ Loop(LShape()) }, 5.0);
  ASSERT_EQ(result.faces.size(), 1u);
  const std::vector<BoundaryNode> corners = NodesOfKind(result.faces[0], VertexKind::Corner);
  ASSERT_EQ(corners.size(), 5u);
  for (const BoundaryNode& corner : corners)
  {
    EXPECT_NEAR(corner.interiorAngle, 90.0, AngleTolerance);
  }
  EXPECT_EQ(result.cornerCount, 6u);
}

TEST(LShapeConcavity, PlainBoundaryNodesAreStraightAndTheLoopStartsAtACorner)
{
  const ags::ConcavityResult result = Mark({ Loop(LShape()) }, 5.0);
  const MarkedLoop& loop = result.faces.at(0).loops.at(0);
  ASSERT_FALSE(loop.nodes.empty());
  EXPECT_NE(loop.nodes.front().kind, VertexKind::Boundary);
  for (const BoundaryNode& node : loop.nodes)
  {
    if (node.kind == VertexKind::Boundary)
    {
      EXPECT_NEAR(node.interiorAngle, 180.0, AngleTolerance);
    }
  }
}

TEST(LShapeConcavity, OuterLoopOfTheFaceIsCounterClockwise)
{
  const std::vector<ags::Face> faces = ags::BuildFaces({ Loop(LShape()) }, false);
  ASSERT_EQ(faces.size(), 1u);
  ASSERT_EQ(faces[0].loops.size(), 1u);
  EXPECT_FALSE(faces[0].loops[0].isHole);
  EXPECT_GT(ags::TwiceSignedArea(faces[0].loops[0].points), 0.0);
}

TEST(PlateWithSlotsConcavity, SlotCornersAreReflexFromTheFaceSideAndOuterCornersConvex)
{
  const ags::ConcavityResult result = Mark(Loops(PlateWithSlots()), 5.0);
  ASSERT_EQ(result.faces.size(), 1u);
  const MarkedFace& face = result.faces[0];
  ASSERT_EQ(face.loops.size(), 3u);

  const MarkedLoop& outer = face.loops[0];
  EXPECT_FALSE(outer.isHole);
  EXPECT_EQ(CountKind(outer, VertexKind::Corner), 4u);
  EXPECT_EQ(CountKind(outer, VertexKind::Reflex), 0u);
  for (std::size_t slot = 1; slot < 3; ++slot)
  {
    const MarkedLoop& hole = face.loops[slot];
    EXPECT_TRUE(hole.isHole);
    EXPECT_EQ(CountKind(hole, VertexKind::Reflex), 4u) << "slot " << slot;
    EXPECT_EQ(CountKind(hole, VertexKind::Corner), 0u) << "slot " << slot;
  }
  for (const BoundaryNode& node : NodesOfKind(face, VertexKind::Reflex))
  {
    EXPECT_NEAR(node.interiorAngle, 270.0, AngleTolerance);
  }
  EXPECT_EQ(result.reflexCornerCount, 8u);
  EXPECT_EQ(result.cornerCount, 12u);
  EXPECT_EQ(result.virtualReflexCount, 0u);
}

TEST(FilletConcavity, CoarseElementSizeGivesOneVirtualReflexVertexOnTheFillet)
{
  const ags::ConcavityResult result = Mark({ Loop(LWithFillet()) }, 12.0);
  ASSERT_EQ(result.faces.size(), 1u);
  const MarkedFace& face = result.faces[0];

  EXPECT_EQ(result.reflexCornerCount, 0u);
  EXPECT_EQ(CountKind(result, VertexKind::Reflex), 0u);
  EXPECT_EQ(result.cornerCount, 5u);
  EXPECT_EQ(result.virtualReflexCount, 1u);
  const std::vector<BoundaryNode> virtuals = NodesOfKind(face, VertexKind::VirtualReflex);
  ASSERT_EQ(virtuals.size(), 1u);

  // On the boundary: on the arc's circle within the chord tolerance of the 10-degree samples.
  const ags::Vec3 centre{ LFilletCentre.x, LFilletCentre.y, 0 };
  EXPECT_LT(std::fabs(Distance(InSpace(face, virtuals[0]), centre) - LFilletRadius), 0.2);
  // And concave by the rule that flagged it.
  EXPECT_TRUE(ags::IsReflex(virtuals[0].interiorAngle, 60.0)) << virtuals[0].interiorAngle;
}

TEST(FilletConcavity, FineElementSizeSeesNoConcavity)
{
  const ags::ConcavityResult result = Mark({ Loop(LWithFillet()) }, 1.0);
  EXPECT_EQ(result.ReflexCount(), 0u);
  EXPECT_EQ(CountKind(result, VertexKind::VirtualReflex), 0u);
  EXPECT_EQ(CountKind(result, VertexKind::Reflex), 0u);
}

TEST(BendConcavity, RunAcrossTheLoopStartGivesOneVirtualVertexAtTheRunMiddle)
{
  // Dent bottom at point 0: the flagged run wraps round the loop's start; at point 180 it
  // does not. Both give one virtual vertex at the dent bottom.
  for (const int start : { 0, 180 })
  {
    SCOPED_TRACE("dent bottom at point " + std::to_string(start));
    const ags::ConcavityResult result = Mark({ Loop(DentedDisc(start)) }, 5.0);
    ASSERT_EQ(result.faces.size(), 1u);
    EXPECT_EQ(result.cornerCount, 0u);
    EXPECT_EQ(result.virtualReflexCount, 1u);
    const std::vector<BoundaryNode> virtuals =
      NodesOfKind(result.faces[0], VertexKind::VirtualReflex);
    ASSERT_EQ(virtuals.size(), 1u);
    EXPECT_LT(Distance(InSpace(result.faces[0], virtuals[0]), { 18, 0, 0 }), 1e-6);
  }
}

TEST(BendConcavity, AUTurnGivesAVirtualVertexOnEachOfItsFillets)
{
  // A slot 0.6 wide into a plate's top, its bottom corners rounded by 0.2: at ElementSize
  // 0.5 (detection spacing 0.35) the flagged run runs round both fillets and turns by 180
  // degrees. One vertex in its middle left the fillets in the virtual faces as vertices of
  // 215 to 235 degrees (a filleted face of the property test); a vertex per right angle
  // puts one on each fillet.
  const ags::Point2 right{ 5.1, 8.2 };
  const ags::Point2 left{ 4.9, 8.2 };
  const Outline slotted = Join({ { { 0, 0 }, { 10, 0 }, { 10, 10 }, { 5.3, 10 } }, Arc(right, 0.2, 0.0, -90.0, 10.0),
    Arc(left, 0.2, -90.0, -180.0, 10.0), { { 4.7, 10 }, { 0, 10 } } });
  const ags::ConcavityResult result = Mark({ Loop(slotted) }, 0.5);
  ASSERT_EQ(result.faces.size(), 1u);
  const std::vector<BoundaryNode> virtuals = NodesOfKind(result.faces[0], VertexKind::VirtualReflex);
  ASSERT_EQ(virtuals.size(), 2u);
  for (const auto& [vertex, centre] : { std::pair{ virtuals[0], right }, std::pair{ virtuals[1], left } })
  {
    EXPECT_LT(Distance(InSpace(result.faces[0], vertex), { centre.x, centre.y, 0 }), 0.2 + 1e-9);
    EXPECT_TRUE(ags::IsReflex(vertex.interiorAngle, 60.0)) << vertex.interiorAngle;
  }
}

/// The point of the input loop at a node's InputPlace: counted from the loop's first input
/// point in the loop's direction, as the adapter's BoundaryParameter is.
ags::Vec3 AtInputPlace(const ags::InputLoop& input, const MarkedLoop& loop, std::size_t node)
{
  const std::size_t m = input.points.size();
  auto point = [&](std::size_t k) {
    return input.points[loop.reversedInput ? (loop.firstInputPoint + m - k % m) % m
                                           : (loop.firstInputPoint + k) % m];
  };
  const ags::InputPlace& place = loop.inputPlaces[node];
  const ags::Vec3 a = point(place.segment);
  return a + place.t * (point(place.segment + 1) - a);
}

TEST(InputPlaces, PutEveryNodeOnTheInputPolyline)
{
  // The fillet (a virtual vertex at 12), a hole given counter-clockwise (turned round), a
  // smooth hole (no corners), all in a tilted plane.
  const Placement tilted = Rotated({ 1, 2, 3 }, 40.0, { 5, -7, 11 });
  const std::vector<std::pair<std::vector<ags::InputLoop>, double>> cases{
    { { Loop(LWithFillet(), tilted) }, 12.0 },
    { { Loop(LWithFillet(), tilted) }, 1.0 },
    { Loops({ Rectangle(0, 0, 100, 60), Rectangle(20, 15, 50, 45) }, tilted), 5.0 },
    { Loops({ Rectangle(0, 0, 100, 60), Circle({ 50, 30 }, 15, 48) }, tilted), 5.0 },
  };
  for (const auto& [loops, elementSize] : cases)
  {
    const ags::ConcavityResult result = Mark(loops, elementSize);
    for (const MarkedFace& face : result.faces)
    {
      for (const MarkedLoop& loop : face.loops)
      {
        ASSERT_EQ(loop.inputPlaces.size(), loop.nodes.size());
        EXPECT_EQ(loop.reversedInput, loop.isHole); // every hole is given counter-clockwise
        for (std::size_t i = 0; i < loop.nodes.size(); ++i)
        {
          const ags::Vec3 onInput = AtInputPlace(loops[loop.inputLoop], loop, i);
          EXPECT_LT(Distance(onInput, InSpace(face, loop.nodes[i])), 1e-9)
            << "node " << i << " of loop " << loop.inputLoop << " at element size " << elementSize;
          EXPECT_LT(loop.inputPlaces[i].t, 1.0);
        }
        // The loop starts on an input point, and goes along the input in order.
        EXPECT_EQ(loop.inputPlaces.front().t, 0.0);
        for (std::size_t i = 1; i < loop.nodes.size(); ++i)
        {
          const ags::InputPlace& a = loop.inputPlaces[i - 1];
          const ags::InputPlace& b = loop.inputPlaces[i];
          EXPECT_TRUE(a.segment < b.segment || (a.segment == b.segment && a.t < b.t))
            << "node " << i;
        }
      }
    }
  }
}

TEST(ReflexRule, IsStrictlyAboveTheThreshold)
{
  EXPECT_FALSE(ags::IsReflex(210.0, 60.0));
  EXPECT_TRUE(ags::IsReflex(210.0 + 1e-9, 60.0));
  EXPECT_FALSE(ags::IsReflex(193.0, 60.0));
}

TEST(ReflexRule, AngleToleranceDecidesWhetherA225DegreeCornerIsReflex)
{
  const std::vector<ags::Face> faces =
    ags::BuildFaces({ Loop(ShapeWithA225DegreeCorner()) }, false);
  for (const double theta : { 60.0, 46.0, 44.0, 0.0 })
  {
    SCOPED_TRACE("theta " + std::to_string(theta));
    ags::ConcavityOptions options = WithElementSize(5.0);
    options.angleTolerance = theta;
    const ags::ConcavityResult result = ags::MarkConcavity(faces, options);
    const std::size_t expected = 225.0 > 270.0 - theta ? 1 : 0;
    EXPECT_EQ(result.reflexCornerCount, expected);
    EXPECT_EQ(result.cornerCount, 5u);
    const std::vector<BoundaryNode> reflex = NodesOfKind(result.faces.at(0), VertexKind::Reflex);
    ASSERT_EQ(reflex.size(), expected);
    if (expected == 1)
    {
      EXPECT_NEAR(reflex[0].interiorAngle, 225.0, AngleTolerance);
      EXPECT_LT(Distance(InSpace(result.faces[0], reflex[0]), { 20, 10, 0 }), PositionTolerance);
    }
  }
}

TEST(CircularHoleConcavity, LargeHoleIsABendNotACorner)
{
  const ags::ConcavityResult result = Mark(PlateWithCircularHole(15.0), 5.0);
  ASSERT_EQ(result.faces.size(), 1u);
  ASSERT_EQ(result.faces[0].loops.size(), 2u);
  EXPECT_EQ(result.ReflexCount(), 0u);
  EXPECT_EQ(CountKind(result, VertexKind::Reflex), 0u);
  EXPECT_EQ(CountKind(result, VertexKind::VirtualReflex), 0u);

  // 27 detection segments round a 94 long circle: phi ~ 180 + 360/27 ~ 193 < 210 everywhere.
  const MarkedLoop& hole = result.faces[0].loops[1];
  EXPECT_EQ(CountKind(hole, VertexKind::Corner), 0u);
  const std::pair<double, double> range = AngleRange(hole);
  EXPECT_GT(range.first, 190.0);
  EXPECT_LT(range.second, 197.0);
}

TEST(CircularHoleConcavity, TinyHoleIsConcaveAllRoundAndGetsFourVirtualVerticesAtQuarterPoints)
{
  const double radius = 2.0;
  const ags::ConcavityResult result = Mark(PlateWithCircularHole(radius), 5.0);
  ASSERT_EQ(result.faces.size(), 1u);
  const MarkedFace& face = result.faces[0];
  ASSERT_EQ(face.loops.size(), 2u);
  EXPECT_EQ(result.reflexCornerCount, 0u);
  EXPECT_EQ(result.virtualReflexCount, 4u);

  const MarkedLoop& hole = face.loops[1];
  std::vector<ags::Vec3> quarters;
  for (const BoundaryNode& node : hole.nodes)
  {
    if (node.kind == VertexKind::VirtualReflex)
    {
      quarters.push_back(InSpace(face, node));
    }
  }
  ASSERT_EQ(quarters.size(), 4u);
  // Quarter points of a circle: on it, and neighbours an inscribed square's side sqrt(2) r apart.
  const ags::Vec3 centre{ 50, 30, 0 };
  for (std::size_t i = 0; i < 4; ++i)
  {
    EXPECT_NEAR(Distance(quarters[i], centre), radius, 1e-9);
    EXPECT_NEAR(Distance(quarters[i], quarters[(i + 1) % 4]), std::sqrt(2.0) * radius, 1e-9);
  }
}

TEST(SmoothHoleConcavity, AVirtualVertexJustShortOfTheLoopsEndIsItsFirstNode)
{
  // A 24-gon hole (radius 0.63, counter-clockwise as given; from Python.PropertyFaces'
  // star:1:1:43191) at ElementSize 0.5: a virtual reflex vertex fell short of the loop's
  // end by rounding, at its first node's point, and was added beside that node: a duplicate
  // point, which stage 2 refused.
  const Outline hole = {
    { 54.61359563735474, 359.7480987442939 },
    { 54.59224000902295, 359.9103108460249 },
    { 54.52962847480655, 360.0614684610911 },
    { 54.43002790729194, 360.19127044782556 },
    { 54.30022592055751, 360.29087101534014 },
    { 54.149068305491284, 360.3534825495566 },
    { 53.98685620376027, 360.37483817788836 },
    { 53.824644102029254, 360.3534825495566 },
    { 53.67348648696303, 360.29087101534014 },
    { 53.5436845002286, 360.19127044782556 },
    { 53.44408393271399, 360.0614684610911 },
    { 53.381472398497586, 359.9103108460249 },
    { 53.360116770165796, 359.7480987442939 },
    { 53.381472398497586, 359.58588664256285 },
    { 53.44408393271399, 359.43472902749664 },
    { 53.5436845002286, 359.3049270407622 },
    { 53.67348648696303, 359.2053264732476 },
    { 53.824644102029254, 359.1427149390312 },
    { 53.98685620376027, 359.1213593106994 },
    { 54.149068305491284, 359.1427149390312 },
    { 54.30022592055751, 359.2053264732476 },
    { 54.43002790729194, 359.3049270407622 },
    { 54.52962847480655, 359.43472902749664 },
    { 54.59224000902295, 359.58588664256285 }
  };
  const ags::ConcavityResult result =
    Mark(Loops({ Rectangle(49.0, 354.7, 59.0, 364.7), hole }), 0.5);
  ASSERT_EQ(result.faces.size(), 1u);
  for (const ags::MarkedLoop& loop : result.faces[0].loops)
  {
    for (std::size_t i = 0; i < loop.nodes.size(); ++i)
    {
      const ags::Point2 next = loop.nodes[(i + 1) % loop.nodes.size()].position;
      EXPECT_GT(ags::Length(next - loop.nodes[i].position), 1e-9) << "nodes " << i << " and the next coincide";
    }
  }
}

} // namespace
