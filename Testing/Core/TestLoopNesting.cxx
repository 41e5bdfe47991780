// SPDX-License-Identifier: GPL-3.0-or-later
// NestLoops: the innermost enclosing loop of each loop by one sweep, on hand-made cases
// where the sweep's order is delicate (equal x, vertical edges, pockets) and against a
// brute-force crossing count on random nests of lattice polygons.
#include "CoreTestShapes.h"
#include "LoopNesting.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace
{
using agstest::Circle;
using agstest::Outline;
using agstest::Rectangle;
using agstest::Reversed;
using ags::NoEnclosingLoop;

struct Box
{
  ags::Point2 low{ HUGE_VAL, HUGE_VAL };
  ags::Point2 high{ -HUGE_VAL, -HUGE_VAL };
};

Box BoxOf(const Outline& loop)
{
  Box box;
  for (const ags::Point2& p : loop)
  {
    box.low = { std::min(box.low.x, p.x), std::min(box.low.y, p.y) };
    box.high = { std::max(box.high.x, p.x), std::max(box.high.y, p.y) };
  }
  return box;
}

/// The nesting from a sweep of the loops whose boxes hold another's (as BuildFaces sweeps),
/// checked against the sweep of every loop's edges.
ags::LoopNesting Nest(const std::vector<Outline>& loops)
{
  std::vector<const Outline*> pointers;
  std::vector<Box> boxes;
  for (const Outline& loop : loops)
  {
    pointers.push_back(&loop);
    boxes.push_back(BoxOf(loop));
  }
  std::vector<bool> holding(loops.size(), false);
  for (std::size_t a = 0; a < loops.size(); ++a)
  {
    for (std::size_t b = 0; b < loops.size(); ++b)
    {
      holding[a] = holding[a] ||
        (b != a && boxes[a].low.x <= boxes[b].low.x && boxes[a].low.y <= boxes[b].low.y &&
          boxes[b].high.x <= boxes[a].high.x && boxes[b].high.y <= boxes[a].high.y);
    }
  }
  const ags::LoopNesting nesting = ags::NestLoops(pointers, holding);
  const ags::LoopNesting everyEdge = ags::NestLoops(pointers, std::vector<bool>(loops.size(), true));
  EXPECT_EQ(nesting.enclosing, everyEdge.enclosing);
  EXPECT_EQ(nesting.depth, everyEdge.depth);
  return nesting;
}

/// Whether p lies inside `loop`, by counting crossings of the ray to its right; exact on
/// lattice points, and p is never on the loop here.
bool Inside(const ags::Point2& p, const Outline& loop)
{
  bool inside = false;
  for (std::size_t i = 0; i < loop.size(); ++i)
  {
    const ags::Point2& a = loop[i];
    const ags::Point2& b = loop[(i + 1) % loop.size()];
    if ((a.y > p.y) != (b.y > p.y))
    {
      // The sign of the crossing's x minus p.x, without a division.
      const double side = (b.x - a.x) * (p.y - a.y) - (p.x - a.x) * (b.y - a.y);
      if ((side > 0) == (b.y > a.y))
      {
        inside = !inside;
      }
    }
  }
  return inside;
}

/// Expects Nest's depth and innermost enclosing loop of each loop to agree with crossing
/// counts of its first point against every other loop.
void ExpectCrossingCountNesting(const std::vector<Outline>& loops, const std::string& label)
{
  const ags::LoopNesting nesting = Nest(loops);
  for (std::size_t l = 0; l < loops.size(); ++l)
  {
    std::size_t depth = 0;
    for (std::size_t other = 0; other < loops.size(); ++other)
    {
      depth += other != l && Inside(loops[l].front(), loops[other]);
    }
    ASSERT_EQ(nesting.depth[l], depth) << label << ", loop " << l;
    if (depth > 0)
    {
      // The innermost enclosing loop: the one inside depth - 1 others.
      const std::size_t around = nesting.enclosing[l];
      ASSERT_NE(around, NoEnclosingLoop) << label << ", loop " << l;
      EXPECT_TRUE(Inside(loops[l].front(), loops[around])) << label << ", loop " << l;
      EXPECT_EQ(nesting.depth[around], depth - 1) << label << ", loop " << l;
    }
    else
    {
      EXPECT_EQ(nesting.enclosing[l], NoEnclosingLoop) << label << ", loop " << l;
    }
  }
}

TEST(LoopNesting, NestedSquaresInEitherOrientation)
{
  const ags::LoopNesting nesting = Nest({ Rectangle(20, 20, 80, 80), Rectangle(0, 0, 100, 100),
    Reversed(Rectangle(40, 40, 60, 60)), Rectangle(200, 0, 210, 10) });
  EXPECT_EQ(nesting.enclosing, (std::vector<std::size_t>{ 1, NoEnclosingLoop, 0, NoEnclosingLoop }));
  EXPECT_EQ(nesting.depth, (std::vector<std::size_t>{ 1, 0, 2, 0 }));
}

TEST(LoopNesting, LoopsInAPocketAreOutsideIt)
{
  // A U whose pocket [10, 20] x [10, 30] holds one square; another square in its left arm;
  // a third above the pocket, between the arms' tips' heights.
  const Outline u{ { 0, 0 }, { 30, 0 }, { 30, 30 }, { 20, 30 }, { 20, 10 }, { 10, 10 }, { 10, 30 },
    { 0, 30 } };
  const ags::LoopNesting nesting = Nest({ u, Rectangle(12, 12, 18, 18), Rectangle(2, 2, 8, 28),
    Rectangle(12, 32, 18, 34) });
  EXPECT_EQ(nesting.enclosing, (std::vector<std::size_t>{ NoEnclosingLoop, NoEnclosingLoop, 0, NoEnclosingLoop }));
}

TEST(LoopNesting, FirstVertexBelowAVertexOrOnAVerticalEdgesLine)
{
  // The hole's lexicographically first vertex (10, 5) lies straight below the outer loop's
  // vertex (10, 20) and on the line of the vertical edges x = 10 of a second hole above it.
  const Outline outer{ { 0, 0 }, { 40, 0 }, { 40, 40 }, { 10, 20 }, { 0, 40 } };
  const Outline diamond{ { 10, 5 }, { 14, 3 }, { 18, 5 }, { 14, 7 } };
  const Outline wall = Rectangle(10, 9, 12, 12);
  const ags::LoopNesting nesting = Nest({ outer, diamond, wall });
  EXPECT_EQ(nesting.enclosing, (std::vector<std::size_t>{ NoEnclosingLoop, 0, 0 }));
}

TEST(LoopNesting, StraightVerticesAndACombsTeeth)
{
  // A comb of five teeth up, edges with 180-degree vertices, a square inside each tooth and
  // one in each gap between them.
  Outline comb{ { 0, 0 }, { 25, 0 }, { 50, 0 } };
  for (int t = 5; t-- > 0;)
  {
    const double x = 10.0 * t;
    comb.push_back({ x + 6, 10 });
    comb.push_back({ x + 6, 30 });
    comb.push_back({ x + 6, 40 });
    comb.push_back({ x, 40 });
    if (t > 0)
    {
      comb.push_back({ x, 10 });
    }
  }
  std::vector<Outline> loops{ comb };
  for (int t = 0; t < 5; ++t)
  {
    loops.push_back(Rectangle(10.0 * t + 2, 20, 10.0 * t + 4, 30));
    if (t < 4)
    {
      loops.push_back(Rectangle(10.0 * t + 7, 20, 10.0 * t + 9, 30));
    }
  }
  const ags::LoopNesting nesting = Nest(loops);
  for (std::size_t l = 1; l < loops.size(); ++l)
  {
    const bool inTooth = l % 2 == 1;
    EXPECT_EQ(nesting.enclosing[l], inTooth ? 0 : NoEnclosingLoop) << "square " << l;
  }
}

/// A star-shaped lattice polygon around `centre`: one vertex per step of `360 / sides`
/// degrees at a random radius in [low, high], rounded to the lattice, either orientation.
Outline Star(const ags::Point2& centre, double low, double high, int sides, std::mt19937& random)
{
  std::uniform_real_distribution<double> radius(low, high);
  Outline star;
  for (int s = 0; s < sides; ++s)
  {
    const double angle = 2.0 * ags::Pi * s / sides;
    const double r = radius(random);
    star.push_back({ std::round(centre.x + r * std::cos(angle)), std::round(centre.y + r * std::sin(angle)) });
  }
  return random() % 2 ? star : Reversed(star);
}

TEST(LoopNesting, RandomLatticeNestsAgreeWithCrossingCounts)
{
  // Per cell of a grid, up to four concentric stars in disjoint radius bands (so nested
  // and apart), inside one plate or loose; lattice points make equal x and vertical edges
  // common. BuildFaces checks that the loops are simple and apart.
  std::mt19937 random(11);
  for (int trial = 0; trial < 200; ++trial)
  {
    std::vector<Outline> loops;
    const int cells = 1 + static_cast<int>(random() % 4);
    if (random() % 2)
    {
      loops.push_back(Rectangle(-60, -60, 100.0 * cells + 60, 160));
    }
    for (int cx = 0; cx < cells; ++cx)
    {
      for (int cy = 0; cy < 2; ++cy)
      {
        const int rings = static_cast<int>(random() % 5);
        // Enough sides that no edge cuts into the next band inwards.
        const int sides = 12 + static_cast<int>(random() % 9);
        for (int ring = 0; ring < rings; ++ring)
        {
          loops.push_back(Star({ 100.0 * cx, 100.0 * cy }, 10.0 * ring + 4, 10.0 * ring + 8, sides, random));
        }
      }
    }
    if (loops.empty())
    {
      continue;
    }
    std::shuffle(loops.begin(), loops.end(), random);
    ASSERT_NO_THROW(ags::BuildFaces(agstest::Loops(loops), false)) << "trial " << trial;
    ExpectCrossingCountNesting(loops, "trial " + std::to_string(trial));
  }
}

TEST(LoopNesting, HolesAndIslandsInARimOfManyVertices)
{
  // A rim of 2,000 vertices (only its edges passing a loop's first vertex are swept), 13 x
  // 13 holes, an island in every fourth hole, either orientation.
  std::vector<Outline> loops{ Circle({ 0, 0 }, 100, 2000) };
  for (int i = -6; i <= 6; ++i)
  {
    for (int j = -6; j <= 6; ++j)
    {
      const Outline hole = Circle({ 10.0 * i, 10.0 * j + 0.5 * i }, 3, 24);
      loops.push_back((i + j) % 2 == 0 ? hole : Reversed(hole));
      if ((i + 2 * j) % 4 == 0)
      {
        loops.push_back(Circle({ 10.0 * i + 0.3, 10.0 * j + 0.5 * i }, 1, 8));
      }
    }
  }
  ExpectCrossingCountNesting(loops, "plate");
}

} // namespace
