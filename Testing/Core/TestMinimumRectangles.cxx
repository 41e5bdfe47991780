// SPDX-License-Identifier: GPL-3.0-or-later
// The reference partition of a rectilinear face into the fewest rectangles (DiagramType
// MinimumRectangles): the chord selection by bipartite matching, and the diagram on faces
// whose minimum is known by hand, including one where taking chords greedily loses.
#include "ChordSelection.h"
#include "CoreTestShapes.h"
#include "InputError.h"
#include "NotchDiagram.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

namespace
{
using namespace agstest;

constexpr double ElementSize = 5.0;

ags::NotchDiagram Rectangles(const std::vector<Outline>& outlines,
  const Placement& placement = InXyPlane())
{
  const ags::ConcavityResult marked = Mark(Loops(outlines, placement), ElementSize);
  ags::NotchDiagramOptions options;
  options.elementSize = ElementSize;
  options.type = ags::DiagramType::MinimumRectangles;
  return ags::BuildNotchDiagram(marked.faces.at(0), options);
}

std::size_t Chosen(const std::vector<bool>& chosen)
{
  return static_cast<std::size_t>(std::count(chosen.begin(), chosen.end(), true));
}

std::size_t ChordCount(const ags::NotchDiagram& diagram)
{
  return static_cast<std::size_t>(std::count_if(diagram.splitLines.begin(),
    diagram.splitLines.end(), [](const ags::SplitLine& line) { return line.resolvesBoth; }));
}

/// A 100 x 100 square with notches 10 wide in its bottom and top edges at x in [30, 40]
/// (20 deep) and [60, 70] (25 deep), and two 10 x 10 notches in its left and right edges at
/// y in [45, 55]: 12 reflex vertices. The four vertical chords (x = 30, 40, 60, 70) are
/// all crossed by the two horizontal ones (y = 45, 55), and there are no other chords.
Outline NotchedSquare()
{
  return { { 0, 0 }, { 30, 0 }, { 30, 20 }, { 40, 20 }, { 40, 0 }, { 60, 0 }, { 60, 25 },
    { 70, 25 }, { 70, 0 }, { 100, 0 }, { 100, 45 }, { 90, 45 }, { 90, 55 }, { 100, 55 },
    { 100, 100 }, { 70, 100 }, { 70, 75 }, { 60, 75 }, { 60, 100 }, { 40, 100 }, { 40, 80 },
    { 30, 80 }, { 30, 100 }, { 0, 100 }, { 0, 55 }, { 10, 55 }, { 10, 45 }, { 0, 45 } };
}

TEST(LargestDisjointChords, TakesEveryChordWhenNoneMeet)
{
  EXPECT_EQ(Chosen(ags::LargestDisjointChords(3, 2, {})), 5u);
}

TEST(LargestDisjointChords, PrefersTwoChordsToTheOneThatCrossesBoth)
{
  // One horizontal chord crossing two vertical ones: the two vertical ones win.
  const std::vector<bool> chosen = ags::LargestDisjointChords(1, 2, { { 0, 0 }, { 0, 1 } });
  EXPECT_EQ(chosen, (std::vector<bool>{ false, true, true }));
}

TEST(LargestDisjointChords, LeavesNoTwoMeetingChordsAndIsAsLargeAsTheMatchingAllows)
{
  // A path h0 - v0 - h1 - v1 - h2: its largest independent set is {h0, h1, h2}.
  const std::vector<std::pair<std::size_t, std::size_t>> meetings{ { 0, 0 }, { 1, 0 }, { 1, 1 },
    { 2, 1 } };
  const std::vector<bool> chosen = ags::LargestDisjointChords(3, 2, meetings);
  EXPECT_EQ(Chosen(chosen), 3u);
  for (const auto& meeting : meetings)
  {
    EXPECT_FALSE(chosen[meeting.first] && chosen[3 + meeting.second]);
  }
}

TEST(LargestDisjointChords, RefusesAMeetingOfAChordThatDoesNotExist)
{
  EXPECT_THROW(ags::LargestDisjointChords(1, 1, { { 0, 1 } }), std::out_of_range);
}

TEST(MinimumRectangles, CutsAnLIntoTwo)
{
  const ags::NotchDiagram diagram = Rectangles({ LShape() });
  EXPECT_EQ(diagram.splitLines.size(), 1u);
  EXPECT_EQ(diagram.partCount, 2u);
}

TEST(MinimumRectangles, UsesTheChordBetweenTheTwoReflexVerticesOfAT)
{
  const ags::NotchDiagram diagram = Rectangles({ TShape() });
  ASSERT_EQ(diagram.splitLines.size(), 1u);
  EXPECT_TRUE(diagram.splitLines[0].resolvesBoth);
  EXPECT_EQ(diagram.partCount, 2u);
}

TEST(MinimumRectangles, TakesTheFourCrossedChordsNotTheTwoCrossingOnes)
{
  // n − L + 1 with n = 12 reflex vertices and L = 4 disjoint chords: 9 rectangles. Taking
  // the two long horizontal chords first would leave 11.
  const ags::NotchDiagram diagram = Rectangles({ NotchedSquare() });
  EXPECT_EQ(diagram.reflexCount, 12u);
  EXPECT_EQ(ChordCount(diagram), 4u);
  for (const ags::SplitLine& line : diagram.splitLines)
  {
    if (line.resolvesBoth)
    {
      EXPECT_NEAR(line.start.x, line.end.x, 1e-9) << "a chosen chord is vertical";
    }
  }
  EXPECT_EQ(diagram.splitLines.size(), 8u);
  EXPECT_EQ(diagram.partCount, 9u);
}

TEST(MinimumRectangles, DoesNotDependOnWhereTheFaceLies)
{
  const ags::NotchDiagram turned =
    Rectangles({ NotchedSquare() }, Scaled(Rotated({ 1, 2, 3 }, 30.0, { 5, -7, 11 }), 0.01));
  EXPECT_EQ(ChordCount(turned), 4u);
  EXPECT_EQ(turned.partCount, 9u);
}

TEST(MinimumRectangles, JoinsHolesWithoutBridges)
{
  // n − L + 1 − h: the plate's two slots have 8 reflex corners and the chords between
  // them and the plate's edges are none, so 8 cuts, 2 of them joining a slot: 7.
  const ags::NotchDiagram diagram = Rectangles(PlateWithSlots());
  EXPECT_TRUE(diagram.bridges.empty());
  EXPECT_EQ(diagram.partCount, 8u - ChordCount(diagram) + 1u - 2u);
}

TEST(MinimumRectangles, RefusesAFaceThatIsNotRectilinear)
{
  try
  {
    Rectangles({ LWithFillet() });
    FAIL() << "a face with a fillet was cut into rectangles";
  }
  catch (const ags::InputError& error)
  {
    EXPECT_NE(std::string(error.what()).find("needs a rectilinear face"), std::string::npos)
      << error.what();
  }
}

TEST(MinimumRectangles, NamesWhereAFaceIsNotRectilinearInTheInputsOwnCoordinates)
{
  // The same face in the plane x = 7: the place is the input's (7, y, z), not the plane's.
  try
  {
    Rectangles({ LWithFillet() }, InPlaneX(7.0));
    FAIL() << "a face with a fillet was cut into rectangles";
  }
  catch (const ags::InputError& error)
  {
    EXPECT_NE(std::string(error.what()).find("at (7, "), std::string::npos) << error.what();
    EXPECT_EQ(std::string(error.what()).find("in the face's plane"), std::string::npos) << error.what();
  }
}

TEST(MinimumRectangles, PartsCountedApartAreTheDiagramsOwnCount)
{
  // Stage 2 counts a large face's parts beside writing its output (countParts off): the
  // count must be the diagram's, crossings and holes joined included, in every diagram,
  // with the pairs of lines the dent and rectangle searches found or without.
  for (const std::vector<Outline>& outlines : { std::vector<Outline>{ NotchedSquare() }, PlateWithSlots() })
  {
    const ags::ConcavityResult marked = Mark(Loops(outlines), ElementSize);
    using ags::DiagramType;
    for (const auto type : { DiagramType::Notch, DiagramType::Dent, DiagramType::MinimumRectangles })
    {
      ags::NotchDiagramOptions options;
      options.elementSize = ElementSize;
      options.type = type;
      const ags::NotchDiagram counted = ags::BuildNotchDiagram(marked.faces.at(0), options);
      options.countParts = false;
      const ags::NotchDiagram uncounted = ags::BuildNotchDiagram(marked.faces.at(0), options);
      EXPECT_GT(counted.partCount, 1u);
      EXPECT_EQ(uncounted.partCount, 0u);
      EXPECT_EQ(ags::CountDiagramParts(uncounted), counted.partCount) << static_cast<int>(type);
      // The stopped lines' pairs, found on the way, count as the count's own search does.
      EXPECT_EQ(uncounted.meetingLines.has_value(), type != DiagramType::Notch);
      ags::NotchDiagram searched = uncounted;
      searched.meetingLines.reset();
      EXPECT_EQ(ags::CountDiagramParts(searched), counted.partCount) << static_cast<int>(type);
    }
  }
}

} // namespace
