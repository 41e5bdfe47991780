// SPDX-License-Identifier: GPL-3.0-or-later
// The segment tree of stage 2's search: the direction sectors its bound relies on cover every
// direction into a box, and the nearest-first walk meets every segment within reach, nearest
// first, also where the boxes are cut at their middles far below the median (a tiny cluster
// far from the rest).
#include "SegmentTree.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

namespace
{
using ags::Point2;
using ags::Segment2;
using ags::SegmentTree;

/// 3,000 segments from random points of a square 100 across, each up to `length` along x
/// and y.
std::vector<Segment2> RandomSegments(std::mt19937& random, double length)
{
  std::uniform_real_distribution<double> coordinate(0.0, 100.0);
  std::uniform_real_distribution<double> fraction(0.0, 1.0);
  std::vector<Segment2> segments;
  for (int i = 0; i < 3000; ++i)
  {
    const Point2 a{ coordinate(random), coordinate(random) };
    segments.push_back({ a, { a.x + length * fraction(random), a.y + length * fraction(random) } });
  }
  return segments;
}

TEST(SegmentTree, TheSectorsTowardABoxHoldTheDirectionOfEveryPointInIt)
{
  std::mt19937 random(7);
  std::uniform_real_distribution<double> coordinate(-10.0, 10.0);
  std::uniform_real_distribution<double> fraction(0.0, 1.0);
  for (int trial = 0; trial < 2000; ++trial)
  {
    const Point2 from{ coordinate(random), coordinate(random) };
    const Point2 a{ coordinate(random), coordinate(random) };
    const Point2 b{ a.x + 3.0 * fraction(random), a.y + 3.0 * fraction(random) };
    const std::uint64_t sectors = SegmentTree::DirectionsTowardBox(from, a, b);
    for (int k = 0; k < 20; ++k)
    {
      // Corners and sides too: the sectors must hold the box's extreme directions.
      const double s = k < 4 ? k % 2 : fraction(random);
      const double t = k < 4 ? k / 2 : fraction(random);
      const Point2 p{ a.x + s * (b.x - a.x), a.y + t * (b.y - a.y) };
      if (!(p.x == from.x && p.y == from.y))
      {
        EXPECT_NE(sectors & SegmentTree::DirectionBit(p - from), 0u) << trial << " " << k;
      }
    }
  }
  EXPECT_EQ(SegmentTree::DirectionsTowardBox({ 1, 1 }, { 0, 0 }, { 2, 2 }), ~std::uint64_t{ 0 });
  // A line and its reverse share a sector.
  EXPECT_EQ(SegmentTree::DirectionBit({ 1, 2 }), SegmentTree::DirectionBit({ -1, -2 }));
}

TEST(SegmentTree, TheWalkMeetsEverySegmentWithinReachNearestFirst)
{
  std::mt19937 random(11);
  std::uniform_real_distribution<double> coordinate(0.0, 100.0);
  std::vector<Segment2> segments = RandomSegments(random, 1.0);
  // A cluster a millionth of the spread across, far from the rest: many middle cuts deep.
  for (int i = 0; i < 200; ++i)
  {
    const Point2 a{ 1e3 + 1e-6 * coordinate(random), 1e3 + 1e-6 * coordinate(random) };
    segments.push_back({ a, a });
  }
  const SegmentTree tree(segments);
  SegmentTree::Cursor cursor(tree);
  const auto all = [](Point2, Point2, const SegmentTree::Reach*) { return true; };
  // From the start of a segment, at whose leaf the walk begins: in the spread, and in the
  // far cluster (its last segment).
  for (const std::size_t start : { std::size_t{ 0 }, std::size_t{ 1234 }, segments.size() - 1 })
  {
    const Point2 from = segments[start].a;
    const double reach = 30.0;
    std::vector<std::size_t> expected;
    for (std::size_t s = 0; s < segments.size(); ++s)
    {
      const Segment2& segment = segments[s];
      const Point2 low{ std::min(segment.a.x, segment.b.x), std::min(segment.a.y, segment.b.y) };
      const Point2 high{ std::max(segment.a.x, segment.b.x), std::max(segment.a.y, segment.b.y) };
      if (SegmentTree::DistanceToBox(from, low, high) <= reach)
      {
        expected.push_back(s);
      }
    }
    cursor.Reset(from, start);
    std::vector<std::size_t> met;
    double last = 0.0;
    for (std::size_t s; (s = cursor.Next(reach, all)) != SegmentTree::NoSegment;)
    {
      const Segment2& segment = segments[s];
      const double distance = SegmentTree::DistanceToBox(from,
        { std::min(segment.a.x, segment.b.x), std::min(segment.a.y, segment.b.y) },
        { std::max(segment.a.x, segment.b.x), std::max(segment.a.y, segment.b.y) });
      EXPECT_GE(distance, last);
      last = distance;
      met.push_back(s);
    }
    std::sort(met.begin(), met.end());
    EXPECT_EQ(met, expected);
    EXPECT_FALSE(expected.empty());
  }
}

TEST(SegmentTree, TheReachesAreTheSameOnAnyNumberOfThreads)
{
  std::mt19937 random(13);
  const std::vector<Segment2> segments = RandomSegments(random, 5.0);
  // Each segment's reach its own box, with a floor and a normal bit of its index.
  const auto reachOf = [&segments](std::size_t s) {
    SegmentTree::Reach reach;
    reach.low = { std::min(segments[s].a.x, segments[s].b.x), std::min(segments[s].a.y, segments[s].b.y) };
    reach.high = { std::max(segments[s].a.x, segments[s].b.x), std::max(segments[s].a.y, segments[s].b.y) };
    reach.endTermFloor = static_cast<double>(s % 97);
    reach.normals = std::uint64_t{ 1 } << (s % 64);
    return reach;
  };
  // What a walk meets, and every reach it is shown, in order.
  const auto walk = [&](std::size_t threads) {
    SegmentTree tree(segments);
    tree.AddReaches(reachOf, {}, threads);
    SegmentTree::Cursor cursor(tree);
    std::vector<double> seen;
    const auto keep = [&seen](Point2, Point2, const SegmentTree::Reach* reach) {
      if (reach)
      {
        seen.insert(seen.end(), { reach->low.x, reach->low.y, reach->high.x, reach->high.y,
          reach->endTermFloor, static_cast<double>(reach->normals % 1000003) });
      }
      return !reach || reach->endTermFloor < 90.0;
    };
    cursor.Reset(segments[17].a, 17);
    for (std::size_t s; (s = cursor.Next(40.0, keep)) != SegmentTree::NoSegment;)
    {
      seen.push_back(static_cast<double>(s));
    }
    return seen;
  };
  const std::vector<double> single = walk(1);
  EXPECT_GT(single.size(), 1000u);
  for (const std::size_t threads : { 2, 3, 7 })
  {
    EXPECT_EQ(walk(threads), single) << threads << " threads";
  }
}

} // namespace
