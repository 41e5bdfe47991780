// SPDX-License-Identifier: GPL-3.0-or-later
// Stage 2 on several threads: the diagram is the same, to the last bit, for any number of
// threads (a large skyline, a general polygon with holes), and an error met by a worker
// thread is the one a single thread reports.
#include "CoreTestShapes.h"
#include "InputError.h"
#include "NotchDiagram.h"
#include "Skyline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <random>
#include <string>
#include <vector>

namespace
{
using namespace agstest;
using ags::NotchDiagram;
using ags::Point2;
using ags::SplitLine;

constexpr double ElementSize = 5.0;
/// Thread counts to compare with one: an even split, an odd one, more than the cores.
constexpr unsigned ThreadCounts[] = { 2, 3, 7 };

ags::NotchDiagramOptions WithThreads(unsigned threads)
{
  ags::NotchDiagramOptions options;
  options.elementSize = ElementSize;
  options.threads = threads;
  return options;
}

/// Exact equality of two lines: the threads must not change a single bit.
void ExpectSameLines(const std::vector<SplitLine>& expected, const std::vector<SplitLine>& actual,
  const std::string& what)
{
  ASSERT_EQ(expected.size(), actual.size()) << what;
  for (std::size_t i = 0; i < expected.size(); ++i)
  {
    const SplitLine& e = expected[i];
    const SplitLine& a = actual[i];
    EXPECT_TRUE(e.from == a.from && e.to == a.to) << what << " " << i << ": other places";
    EXPECT_EQ(e.start.x, a.start.x) << what << " " << i;
    EXPECT_EQ(e.start.y, a.start.y) << what << " " << i;
    EXPECT_EQ(e.end.x, a.end.x) << what << " " << i;
    EXPECT_EQ(e.end.y, a.end.y) << what << " " << i;
    EXPECT_EQ(e.factor, a.factor) << what << " " << i;
    EXPECT_EQ(e.resolvesBoth, a.resolvesBoth) << what << " " << i;
    EXPECT_EQ(e.endsOnLine, a.endsOnLine) << what << " " << i;
  }
}

/// The diagram of `face` with each of ThreadCounts is the one-thread diagram, returned.
NotchDiagram ExpectSameForAnyThreadCount(const ags::MarkedFace& face, ags::NotchDiagramOptions options)
{
  options.threads = 1;
  const NotchDiagram single = ags::BuildNotchDiagram(face, options);
  // Enough reflex vertices that every count in ThreadCounts is used.
  EXPECT_GE(single.reflexCount, 2000u);
  for (unsigned threads : ThreadCounts)
  {
    options.threads = threads;
    const NotchDiagram parallel = ags::BuildNotchDiagram(face, options);
    const std::string what = std::to_string(threads) + " threads:";
    EXPECT_EQ(single.reflexCount, parallel.reflexCount) << what;
    EXPECT_EQ(single.partCount, parallel.partCount) << what;
    ExpectSameLines(single.splitLines, parallel.splitLines, what + " split line");
    ExpectSameLines(single.bridges, parallel.bridges, what + " bridge");
    ExpectSameLines(single.candidates, parallel.candidates, what + " candidate");
  }
  return single;
}

/// A skyline of bars 10 wide on a base 40 high, every point moved by up to 2 in x and y:
/// a general polygon, with reflex vertices of many angles.
Outline JitteredSkyline(std::size_t vertexCount)
{
  std::mt19937 random(7);
  std::uniform_real_distribution<double> jitter(-2.0, 2.0);
  Outline outline;
  for (const Point2& p : ags::bench::Skyline(vertexCount))
  {
    const double x = 10.0 * p.x + jitter(random);
    outline.push_back({ x, (p.y > 0.0 ? 10.0 * p.y + 40.0 : 0.0) + jitter(random) });
  }
  return outline;
}

TEST(NotchDiagramThreads, LargeSkylineIsTheSameForAnyThreadCount)
{
  const auto marked = Mark({ Loop(ags::bench::Skyline(6000)) }, ElementSize);
  ags::NotchDiagramOptions options = WithThreads(1);
  ExpectSameForAnyThreadCount(marked.faces.at(0), options);
  options.keepCandidates = true;
  ExpectSameForAnyThreadCount(marked.faces.at(0), options);
}

TEST(NotchDiagramThreads, SkylineWhoseSetUpRunsOnThreadsIsTheSameForAnyThreadCount)
{
  // Enough nodes (8,192 at least) that the nodes' set-up runs in blocks on the threads while
  // the calling thread builds the segment tree.
  const auto marked = Mark({ Loop(ags::bench::Skyline(40000)) }, ElementSize);
  ExpectSameForAnyThreadCount(marked.faces.at(0), WithThreads(1));
}

TEST(NotchDiagramThreads, PolygonWithHolesIsTheSameForAnyThreadCount)
{
  const Outline outline = JitteredSkyline(5000);
  std::vector<Outline> outlines{ outline };
  // Round holes in the base, every 40 bars.
  for (double x = 25.0; x < outline[1].x - 25.0; x += 400.0)
  {
    outlines.push_back(Circle({ x, 20.0 }, 12.0, 48));
  }
  const auto marked = Mark(Loops(outlines), ElementSize);
  ASSERT_EQ(marked.faces.size(), 1u);
  ASSERT_EQ(marked.faces[0].loops.size(), outlines.size());
  ags::NotchDiagramOptions options = WithThreads(1);
  options.smoothHoleSplits = 0; // holes that no split line reaches get bridges
  EXPECT_FALSE(ExpectSameForAnyThreadCount(marked.faces[0], options).bridges.empty());
}

/// A square hole whose top-right corner looks only at a frozen round hole beside it: no
/// boundary vertex to end on, no pair vertex allowed, so that corner has no split line.
void AddPocket(std::vector<Outline>& outlines, Point2 corner)
{
  const double radius = 60.0;
  const double distance = 1.15 * radius; // close enough to fill the corner's whole sector
  outlines.push_back(Circle({ corner.x + distance * std::sqrt(0.5), corner.y + distance * std::sqrt(0.5) },
    radius, 72));
  outlines.push_back(Rectangle(corner.x - 10, corner.y - 10, corner.x, corner.y));
}

TEST(NotchDiagramThreads, AnErrorInAWorkerIsTheFirstError)
{
  // Square holes, the first 400 of them before one pocket and 350 between it and another:
  // the two pockets' reflex vertices fall into later chunks than the first, for every
  // thread count, and both fail.
  std::vector<Outline> outlines{ Rectangle(0, 0, 1000, 1000) };
  for (int i = 0; i < 750; ++i)
  {
    if (i == 400)
    {
      AddPocket(outlines, { 810, 210 });
    }
    const double x = 20.0 + 20.0 * (i % 30);
    const double y = 20.0 + 20.0 * (i / 30);
    outlines.push_back(Rectangle(x, y, x + 8, y + 8));
  }
  AddPocket(outlines, { 810, 710 });
  const auto marked = Mark(Loops(outlines), ElementSize);
  ASSERT_EQ(marked.faces.size(), 1u);
  const ags::MarkedFace& face = marked.faces[0];
  ASSERT_EQ(face.loops.size(), outlines.size());
  std::vector<bool> frozen(outlines.size(), false);
  frozen[401] = frozen[outlines.size() - 2] = true; // the round holes
  ags::NotchDiagramOptions options = WithThreads(1);
  options.smoothHoleSplits = 0; // no virtual reflex vertex on the round holes to end on

  auto message = [&](unsigned threads) -> std::string {
    options.threads = threads;
    try
    {
      ags::BuildNotchDiagram(face, options, frozen);
    }
    catch (const ags::InputError& error)
    {
      return error.what();
    }
    return "no error";
  };
  const std::string single = message(1);
  // The first pocket's square, loop 402, holds the first reflex vertex without a line.
  EXPECT_NE(single.find("has no admissible split line"), std::string::npos) << single;
  EXPECT_NE(single.find("of loop 402 "), std::string::npos) << single;
  for (unsigned threads : ThreadCounts)
  {
    EXPECT_EQ(single, message(threads)) << threads << " threads";
  }
}

} // namespace
