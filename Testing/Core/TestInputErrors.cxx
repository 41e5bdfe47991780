// SPDX-License-Identifier: GPL-3.0-or-later
// Every violation of the input contract throws ags::InputError with a message that says
// what is wrong and names the loop.
#include "CoreTestShapes.h"

#include "Faces.h"
#include "InputError.h"

#include <gtest/gtest.h>

#include <chrono>
#include <limits>
#include <ostream>
#include <string>

namespace
{
using namespace agstest;
using ags::InputLoop;

constexpr double NaN = std::numeric_limits<double>::quiet_NaN();
constexpr double Infinity = std::numeric_limits<double>::infinity();

::testing::AssertionResult Contains(const std::string& text, const std::string& part)
{
  if (text.find(part) != std::string::npos)
  {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << "\"" << text << "\" does not contain \"" << part << "\"";
}

/// The message of the InputError that BuildFaces throws; a test failure when it accepts the
/// input. Any other exception escapes and fails the test.
std::string BuildFacesError(const std::vector<InputLoop>& loops, bool groupByFaceId = false)
{
  try
  {
    ags::BuildFaces(loops, groupByFaceId);
  }
  catch (const ags::InputError& error)
  {
    return error.what();
  }
  ADD_FAILURE() << "BuildFaces accepted the input";
  return {};
}

/// The same for MarkConcavity on valid faces.
std::string MarkConcavityError(const std::vector<ags::Face>& faces,
  const ags::ConcavityOptions& options)
{
  try
  {
    ags::MarkConcavity(faces, options);
  }
  catch (const ags::InputError& error)
  {
    return error.what();
  }
  ADD_FAILURE() << "MarkConcavity accepted the options";
  return {};
}

/// A valid square, far from the loops under test, so that the bad loop is "loop 1".
InputLoop ValidSquare()
{
  return Loop(Rectangle(-100, -100, -90, -90));
}

InputLoop LoopWithPoint(Outline outline, std::size_t index, ags::Vec3 point)
{
  InputLoop loop = Loop(outline);
  loop.points.at(index) = point;
  return loop;
}

// ---- One bad loop after a valid one --------------------------------------------------------

struct BadLoopCase
{
  std::string name;
  InputLoop loop;
  std::string telling; ///< a word the message must contain
};

/// Lets GoogleTest print the case by its name.
void PrintTo(const BadLoopCase& testCase, std::ostream* os)
{
  *os << testCase.name;
}

class BadLoop : public ::testing::TestWithParam<BadLoopCase>
{
};

TEST_P(BadLoop, ThrowsInputErrorThatSaysWhatAndNamesTheLoop)
{
  const std::string message = BuildFacesError({ ValidSquare(), GetParam().loop });
  EXPECT_TRUE(Contains(message, GetParam().telling));
  EXPECT_TRUE(Contains(message, "loop 1"));
}

INSTANTIATE_TEST_SUITE_P(InputContract, BadLoop,
  ::testing::Values(
    BadLoopCase{ "TwoPoints", Loop({ { 0, 0 }, { 10, 0 } }), "at least 3" },
    BadLoopCase{ "NoPoints", InputLoop{}, "at least 3" },
    BadLoopCase{ "NaNCoordinate", LoopWithPoint(Rectangle(0, 0, 10, 10), 2, { 10, NaN, 0 }),
      "non-finite" },
    BadLoopCase{ "InfiniteCoordinate",
      LoopWithPoint(Rectangle(0, 0, 10, 10), 1, { Infinity, 0, 0 }), "non-finite" },
    BadLoopCase{ "DuplicateConsecutivePoints",
      Loop({ { 0, 0 }, { 10, 0 }, { 10, 0 }, { 10, 10 }, { 0, 10 } }), "duplicate" },
    BadLoopCase{ "ClosingPointRepeated",
      Loop({ { 0, 0 }, { 10, 0 }, { 10, 10 }, { 0, 10 }, { 0, 0 } }), "duplicate" },
    BadLoopCase{ "CollinearPoints", Loop({ { 0, 0 }, { 5, 0 }, { 10, 0 } }), "zero area" },
    // An asymmetric bow-tie: its lobes do not cancel, so the area check lets it through.
    BadLoopCase{ "BowTie", Loop({ { 0, 0 }, { 10, 10 }, { 10, 0 }, { 0, 20 } }),
      "intersects itself" },
    BadLoopCase{ "NonPlanar", LoopWithPoint(Rectangle(0, 0, 10, 10), 2, { 10, 10, 1 }),
      "not planar" },
    BadLoopCase{ "TooSmallForDoubles", Loop(Rectangle(0, 0, 1e-120, 1e-120)), "double precision" },
    BadLoopCase{ "TooLargeForDoubles", Loop(Rectangle(0, 0, 1e120, 1e120)), "double precision" }),
  [](const ::testing::TestParamInfo<BadLoopCase>& test) { return test.param.name; });

TEST(BadLoopMessage, SaysWhereEdgesCrossInTheInputsCoordinates)
{
  // A clockwise bow-tie in the plane z = 3: the face's own plane runs the other way up
  // (its y axis is the input's -y), but the message gives the crossing as the input has it.
  const std::string message =
    BuildFacesError({ Loop({ { 0, 0 }, { 0, 20 }, { 10, 0 }, { 10, 10 } }, Rotated({ 0, 0, 1 }, 0.0, { 0, 0, 3 })) });
  EXPECT_TRUE(Contains(message, "intersects itself")) << message;
  EXPECT_TRUE(Contains(message, "at (6.66667, 6.66667, 3)")) << message;
}

TEST(BadLoopMessage, DeferredSimplicityChecksThrowWhatBuildFacesWould)
{
  // The bow-tie alone in its plane is left to the checks; the square in another plane is
  // simple. Deferred, a later error of BuildFaces (the crossing squares, smaller, in a third
  // plane: their plane is grouped after the bow-tie's) still comes after the bow-tie's.
  const InputLoop bowTie =
    Loop({ { 0, 0 }, { 0, 20 }, { 10, 0 }, { 10, 10 } }, Rotated({ 0, 0, 1 }, 0.0, { 0, 0, 3 }));
  const InputLoop square = Loop(Rectangle(0, 0, 10, 10), Rotated({ 0, 0, 1 }, 0.0, { 0, 0, 5 }));
  const std::string expected = BuildFacesError({ bowTie, square });
  ags::SimplicityChecks deferred;
  EXPECT_EQ(ags::BuildFaces({ bowTie, square }, false, {}, 1, &deferred).size(), 2u);
  ASSERT_EQ(deferred.pending.size(), 2u);
  try
  {
    deferred.Run();
    ADD_FAILURE() << "the deferred checks accepted the bow-tie";
  }
  catch (const ags::InputError& error)
  {
    EXPECT_EQ(std::string(error.what()), expected);
  }
  const InputLoop crossing = Loop(Rectangle(4, 4, 10, 10), Rotated({ 0, 0, 1 }, 0.0, { 0, 0, 7 }));
  const InputLoop crossed = Loop(Rectangle(0, 0, 6, 6), Rotated({ 0, 0, 1 }, 0.0, { 0, 0, 7 }));
  try
  {
    ags::BuildFaces({ bowTie, crossing, crossed }, false, {}, 1, &deferred);
    ADD_FAILURE() << "BuildFaces accepted the crossing squares";
  }
  catch (const ags::InputError& error)
  {
    EXPECT_EQ(std::string(error.what()), BuildFacesError({ bowTie, crossing, crossed }));
    EXPECT_TRUE(Contains(error.what(), "intersects itself")) << error.what();
  }
}

TEST(LoopSizes, LoopsAsSmallOrAsLargeAsTheRangeAllowsAreMeasuredWithoutUnderflow)
{
  // Squared coordinates of these would underflow to 0 or overflow to inf: the area check
  // measures the loops scaled to a unit box.
  for (double size : { 1e-100, 1e-50, 1e50, 0.7e100 })
  {
    EXPECT_NO_THROW(ags::BuildFaces({ Loop(Rectangle(0, 0, size, size)) }, false)) << size;
  }
}

TEST(BadLoopMessage, NamesTheInputCellWhenKnown)
{
  InputLoop twoPoints = Loop({ { 0, 0 }, { 10, 0 } });
  twoPoints.sourceCell = 42;
  EXPECT_TRUE(Contains(BuildFacesError({ twoPoints }), "input cell 42"));
}

// ---- Loops against each other --------------------------------------------------------------

TEST(BadLoops, TwoCrossingLoopsAreRejectedNamingBoth)
{
  const std::string message = BuildFacesError(
    { ValidSquare(), Loop(Rectangle(0, 0, 10, 10)), Loop(Rectangle(5, 5, 15, 15)) });
  EXPECT_TRUE(Contains(message, "cross"));
  EXPECT_TRUE(Contains(message, "loop 1"));
  EXPECT_TRUE(Contains(message, "loop 2"));
}

/// A 400-gon plate of radius 100 with 13 x 13 24-gon holes 10 apart; with a hole that
/// crosses the rim (loop 170) and one that crosses hole 126 (loop 170 or 171).
std::vector<InputLoop> PlateWithCrossings(bool rimCrossed, bool holesCrossed)
{
  std::vector<Outline> loops{ Circle({ 0, 0 }, 100, 400) };
  for (int i = -6; i <= 6; ++i)
  {
    for (int j = -6; j <= 6; ++j)
    {
      loops.push_back(Circle({ 10.0 * i, 10.0 * j }, 2, 24));
    }
  }
  if (rimCrossed)
  {
    loops.push_back(Circle({ 99, 5 }, 3, 24));
  }
  if (holesCrossed)
  {
    loops.push_back(Circle({ 33, 21 }, 2, 24));
  }
  return Loops(loops);
}

TEST(BadLoops, CrossingsOnAPlateOfHolesAreNamedAsByTheSearchOverAllEdges)
{
  // The search across loops looks only at the edges that may meet another loop's (here
  // none of the rim's far from the crossing hole); the error names the crossing the search
  // over every edge met first, as it did before (these messages are that search's).
  EXPECT_NO_THROW(ags::BuildFaces(PlateWithCrossings(false, false), false));
  EXPECT_EQ(BuildFacesError(PlateWithCrossings(true, false)),
    "loop 170 and loop 0 touch or cross (edge 19 and edge 1) at (99.9732, 2.18372, 0)");
  EXPECT_EQ(BuildFacesError(PlateWithCrossings(false, true)),
    "loop 170 and loop 126 touch or cross (edge 15 and edge 22) at (31.8809, 19.3593, 0)");
  EXPECT_EQ(BuildFacesError(PlateWithCrossings(true, true)),
    "loop 170 and loop 0 touch or cross (edge 19 and edge 1) at (99.9732, 2.18372, 0)");
}

TEST(BadLoops, LoopsTouchingAtAVertexAreRejected)
{
  const std::string message = BuildFacesError(
    { ValidSquare(), Loop(Rectangle(0, 0, 10, 10)), Loop(Rectangle(10, 10, 20, 20)) });
  EXPECT_TRUE(Contains(message, "touch"));
  EXPECT_TRUE(Contains(message, "loop 1"));
}

TEST(BadLoops, HoleTouchingTheOuterLoopAtAVertexIsRejected)
{
  const std::string message = BuildFacesError(
    { Loop(Rectangle(0, 0, 10, 10)), Loop({ { 0, 0 }, { 5, 2 }, { 2, 5 } }) });
  EXPECT_TRUE(Contains(message, "touch"));
  EXPECT_TRUE(Contains(message, "loop 1"));
}

TEST(BadLoops, HoleFarOutsideItsFacesOuterLoopIsRejected)
{
  const std::string message = BuildFacesError({ Loop(Rectangle(0, 0, 10, 10), InXyPlane(), 1),
                                                Loop(Rectangle(20, 0, 25, 5), InXyPlane(), 1) },
    true);
  EXPECT_TRUE(Contains(message, "outside"));
  EXPECT_TRUE(Contains(message, "loop 1"));
}

TEST(BadLoops, HoleInTheNotchOfAnLShapedOuterLoopIsRejected)
{
  // Inside the outer loop's bounding box, yet outside the outer loop.
  const std::string message = BuildFacesError(
    { Loop(LShape(), InXyPlane(), 1), Loop(Rectangle(30, 30, 40, 40), InXyPlane(), 1) }, true);
  EXPECT_TRUE(Contains(message, "outside"));
  EXPECT_TRUE(Contains(message, "loop 1"));
}

TEST(BadLoops, IslandSharingTheFaceIdOfItsHoleIsRejected)
{
  const std::string message = BuildFacesError({ Loop(Rectangle(0, 0, 100, 100), InXyPlane(), 1),
                                                Loop(Rectangle(20, 20, 80, 80), InXyPlane(), 1),
                                                Loop(Rectangle(40, 40, 60, 60), InXyPlane(), 1) },
    true);
  EXPECT_TRUE(Contains(message, "inside the hole"));
  EXPECT_TRUE(Contains(message, "loop 2"));
}

TEST(BadLoops, LoopOfAFaceIdOutOfThePlaneOfItsOuterLoopIsRejected)
{
  const std::string message = BuildFacesError({ Loop(Rectangle(0, 0, 10, 10), InXyPlane(), 1),
                                                Loop(Rectangle(2, 2, 5, 5), InPlaneX(5.0), 1) },
    true);
  EXPECT_TRUE(Contains(message, "plane"));
  EXPECT_TRUE(Contains(message, "loop 1"));
}

TEST(BadLoops, EmptyLoopListIsRejected)
{
  EXPECT_TRUE(Contains(BuildFacesError({}), "no loops"));
}

// ---- Options ---------------------------------------------------------------------------------

class BadElementSize : public ::testing::TestWithParam<double>
{
};

TEST_P(BadElementSize, IsRejectedNamingElementSize)
{
  const std::vector<ags::Face> faces = ags::BuildFaces({ Loop(LShape()) }, false);
  EXPECT_TRUE(Contains(MarkConcavityError(faces, WithElementSize(GetParam())), "ElementSize"));
}

INSTANTIATE_TEST_SUITE_P(
  NotPositiveOrNotFinite, BadElementSize, ::testing::Values(0.0, -1.0, NaN, Infinity));

TEST(NodeBudget, TinyElementSizeIsRejectedQuicklyWithoutAllocatingTheNodes)
{
  const std::vector<ags::Face> faces = ags::BuildFaces(Loops(PlateWithSlots()), false);
  const auto start = std::chrono::steady_clock::now();
  // ~8e11 nodes would be needed: allocating them would take terabytes.
  const std::string message = MarkConcavityError(faces, WithElementSize(1e-9));
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
  EXPECT_TRUE(Contains(message, "MaximumNodeCount"));
  EXPECT_TRUE(Contains(message, "loop 0")); // the plate's outer loop is the largest
  EXPECT_LT(elapsed.count(), 1.0);
}

TEST(NodeBudget, LimitIsInclusive)
{
  const std::vector<ags::Face> faces = ags::BuildFaces({ Loop(LShape()) }, false);
  const ags::ConcavityResult unlimited = ags::MarkConcavity(faces, WithElementSize(5.0));
  const std::size_t needed = unlimited.faces.at(0).loops.at(0).nodes.size(); // no virtuals

  ags::ConcavityOptions options = WithElementSize(5.0);
  options.maximumNodeCount = needed;
  EXPECT_NO_THROW(ags::MarkConcavity(faces, options));
  options.maximumNodeCount = needed - 1;
  EXPECT_TRUE(Contains(MarkConcavityError(faces, options), "MaximumNodeCount"));
}

} // namespace
