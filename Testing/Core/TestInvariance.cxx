// SPDX-License-Identifier: GPL-3.0-or-later
// Stage 1 does not depend on where a face lies in space nor on the unit of length, as long
// as the element size scales with the face.
#include "CoreTestShapes.h"

#include <gtest/gtest.h>

#include <ostream>
#include <string>

namespace
{
using namespace agstest;
using ags::ConcavityResult;

/// A shape with the element size it is marked at in the xy-plane at scale 1.
struct Shape
{
  std::string name;
  std::vector<Outline> outlines;
  double elementSize;
};

std::vector<Shape> Shapes()
{
  return { { "plate with slots", PlateWithSlots(), 5.0 },
    { "L with fillet", { LWithFillet() }, 12.0 } };
}

ConcavityResult MarkPlaced(const Shape& shape, const Placement& placement)
{
  return Mark(Loops(shape.outlines, placement), shape.elementSize * placement.scale);
}

class PlacedShapes : public ::testing::TestWithParam<PlacementCase>
{
};

TEST_P(PlacedShapes, GiveTheSameCountsAndVertexKindsAsInTheXyPlane)
{
  const Placement& placement = GetParam().placement;
  for (const Shape& shape : Shapes())
  {
    SCOPED_TRACE(shape.name);
    const ConcavityResult reference = MarkPlaced(shape, InXyPlane());
    const ConcavityResult placed = MarkPlaced(shape, placement);
    EXPECT_EQ(placed.cornerCount, reference.cornerCount);
    EXPECT_EQ(placed.reflexCornerCount, reference.reflexCornerCount);
    EXPECT_EQ(placed.virtualReflexCount, reference.virtualReflexCount);
    ASSERT_EQ(placed.faces.size(), reference.faces.size());
    for (std::size_t f = 0; f < reference.faces.size(); ++f)
    {
      ASSERT_EQ(placed.faces[f].loops.size(), reference.faces[f].loops.size());
      for (std::size_t l = 0; l < reference.faces[f].loops.size(); ++l)
      {
        SCOPED_TRACE("face " + std::to_string(f) + ", loop " + std::to_string(l));
        EXPECT_EQ(placed.faces[f].loops[l].isHole, reference.faces[f].loops[l].isHole);
        EXPECT_EQ(Kinds(placed.faces[f].loops[l]), Kinds(reference.faces[f].loops[l]));
      }
    }
  }
}

TEST_P(PlacedShapes, PutTheNodesWhereThePlacementTakesTheReferenceNodes)
{
  const Placement& placement = GetParam().placement;
  for (const Shape& shape : Shapes())
  {
    SCOPED_TRACE(shape.name);
    const ConcavityResult reference = MarkPlaced(shape, InXyPlane());
    const ConcavityResult placed = MarkPlaced(shape, placement);
    ASSERT_EQ(placed.faces.size(), reference.faces.size());
    for (std::size_t f = 0; f < reference.faces.size(); ++f)
    {
      ASSERT_EQ(placed.faces[f].loops.size(), reference.faces[f].loops.size());
      for (std::size_t l = 0; l < reference.faces[f].loops.size(); ++l)
      {
        const std::vector<ags::BoundaryNode>& expected = reference.faces[f].loops[l].nodes;
        const std::vector<ags::BoundaryNode>& actual = placed.faces[f].loops[l].nodes;
        ASSERT_EQ(actual.size(), expected.size());
        for (std::size_t i = 0; i < expected.size(); ++i)
        {
          const ags::Vec3 where = InSpace(reference.faces[f], expected[i]);
          const ags::Vec3 placedWhere = placement.Apply({ where.x, where.y });
          const double tolerance = 1e-9 * placement.scale;
          EXPECT_LT(Distance(InSpace(placed.faces[f], actual[i]), placedWhere), tolerance)
            << "face " << f << ", loop " << l << ", node " << i;
          EXPECT_NEAR(actual[i].interiorAngle, expected[i].interiorAngle, 1e-6);
        }
      }
    }
  }
}

const Placement Tilted = Rotated({ 1, 2, 3 }, 30.0, { 10, -20, 30 });

INSTANTIATE_TEST_SUITE_P(Placements, PlacedShapes,
  ::testing::Values(PlacementCase{ "RotatedAndTranslated", Tilted },
    PlacementCase{ "ScaledBy1em3", Scaled(InXyPlane(), 1e-3) },
    PlacementCase{ "ScaledBy1e3", Scaled(InXyPlane(), 1e3) },
    PlacementCase{ "RotatedTranslatedScaledBy1em3", Scaled(Tilted, 1e-3) },
    PlacementCase{ "RotatedTranslatedScaledBy1e3", Scaled(Tilted, 1e3) },
    PlacementCase{ "InPlaneX5", InPlaneX(5.0) }),
  [](const ::testing::TestParamInfo<PlacementCase>& test) { return test.param.name; });

TEST(ReferenceShapes, HaveTheExpectedCountsInTheXyPlane)
{
  // Guards the invariance tests against comparing two equally wrong results.
  const std::vector<Shape> shapes = Shapes();
  const ConcavityResult plate = MarkPlaced(shapes[0], InXyPlane());
  EXPECT_EQ(plate.reflexCornerCount, 8u);
  EXPECT_EQ(plate.virtualReflexCount, 0u);
  const ConcavityResult fillet = MarkPlaced(shapes[1], InXyPlane());
  EXPECT_EQ(fillet.reflexCornerCount, 0u);
  EXPECT_EQ(fillet.virtualReflexCount, 1u);
}

} // namespace
