// SPDX-License-Identifier: GPL-3.0-or-later
// The dent diagram's lines stopped at earlier lines (StopAtEarlierLines): the nearest
// crossing with an earlier line as stopped, no stop where lines share an end or cross
// within the tolerance of an end or come from the same vertex, ties kept as the grid of the
// full lines visited them, and a large star's extensions as the rule that visits every
// earlier line whose box meets the line's; the pairs of lines that meet (MeetingPairs), as
// the pairs of boxes that meet but for pairs that do not.
#include "StoppedLines.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <random>
#include <tuple>
#include <utility>
#include <vector>

namespace
{
using ags::LineStop;
using ags::Point2;
using ags::Segment2;

constexpr double Tolerance = 1e-9;

/// Lines of origins 0, 1, 2, ... (no two of one vertex).
std::vector<std::size_t> OwnOrigins(std::size_t count)
{
  std::vector<std::size_t> origins(count);
  for (std::size_t i = 0; i < count; ++i)
  {
    origins[i] = i;
  }
  return origins;
}

/// The rule as stage 2 had it before the walk along the stopped lines: every earlier line
/// whose box meets the line's, in the order the grid of the full lines reports them, taken
/// when it crosses more than the tolerance before the crossing taken so far.
std::vector<LineStop> EveryEarlierLine(
  const std::vector<Segment2>& lines, const std::vector<std::size_t>& origins, double tolerance)
{
  const ags::SegmentGrid grid(lines);
  std::vector<Segment2> stopped = lines;
  std::vector<LineStop> stops(lines.size());
  for (std::size_t i = 0; i < lines.size(); ++i)
  {
    const Segment2& line = lines[i];
    const Point2 d = line.b - line.a;
    const double alongTolerance = tolerance / ags::Length(d);
    LineStop& stop = stops[i];
    grid.VisitBox({ std::min(line.a.x, line.b.x), std::min(line.a.y, line.b.y) },
      { std::max(line.a.x, line.b.x), std::max(line.a.y, line.b.y) }, [&](std::size_t j) {
        if (j >= i || origins[j] == origins[i] || !ags::SegmentsCross(line, stopped[j]))
        {
          return;
        }
        const Point2 e = stopped[j].b - stopped[j].a;
        const double acrossTolerance = tolerance / ags::Length(e);
        const double denominator = ags::Cross(d, e);
        const double along = ags::Cross(stopped[j].a - line.a, e) / denominator;
        const double across = ags::Cross(stopped[j].a - line.a, d) / denominator;
        if (along > alongTolerance && along < stop.fraction - alongTolerance && across > acrossTolerance &&
          across < 1.0 - acrossTolerance)
        {
          stop = { along, j };
        }
      });
    if (stop.line != LineStop::NoLine)
    {
      stopped[i].b = line.a + stop.fraction * d;
    }
  }
  return stops;
}

void ExpectSameStops(const std::vector<LineStop>& actual, const std::vector<LineStop>& expected)
{
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t i = 0; i < actual.size(); ++i)
  {
    EXPECT_EQ(actual[i].line, expected[i].line) << "line " << i;
    EXPECT_EQ(actual[i].fraction, expected[i].fraction) << "line " << i;
  }
}

TEST(StoppedLines, ALineStopsAtTheNearestOfTheEarlierLinesItCrosses)
{
  // Three verticals, the nearest to the horizontal's start neither the first nor the last.
  const std::vector<Segment2> lines{ { { 6, -5 }, { 6, 5 } }, { { 3, -5 }, { 3, 5 } }, { { 9, -5 }, { 9, 5 } },
    { { 0, 0 }, { 10, 0 } } };
  const std::vector<LineStop> stops = ags::StopAtEarlierLines(lines, OwnOrigins(4), Tolerance);
  for (std::size_t i = 0; i < 3; ++i)
  {
    EXPECT_EQ(stops[i].line, LineStop::NoLine);
    EXPECT_EQ(stops[i].fraction, 1.0);
  }
  EXPECT_EQ(stops[3].line, 1u);
  EXPECT_DOUBLE_EQ(stops[3].fraction, 0.3);
}

TEST(StoppedLines, AnEarlierLineStopsLaterOnesOnlyWhereItRunsAsStopped)
{
  // The vertical stops at the first horizontal; the second horizontal crosses where the
  // vertical would have run, and runs on.
  const std::vector<Segment2> lines{ { { 0, 0 }, { 10, 0 } }, { { 5, -5 }, { 5, 5 } }, { { 0, 2 }, { 10, 2 } } };
  const std::vector<LineStop> stops = ags::StopAtEarlierLines(lines, OwnOrigins(3), Tolerance);
  EXPECT_EQ(stops[1].line, 0u);
  EXPECT_DOUBLE_EQ(stops[1].fraction, 0.5);
  EXPECT_EQ(stops[2].line, LineStop::NoLine);
}

TEST(StoppedLines, LinesThatShareAnEndOrEndOnALineDoNotStopEachOther)
{
  const std::vector<Segment2> lines{ { { 0, 0 }, { 10, 0 } }, { { 0, 0 }, { 0, 10 } },
    { { 5, 0 }, { 5, 5 } }, { { 5, -5 }, { 5, 0 } }, { { 10, 0 }, { 0, 10 } } };
  for (const LineStop& stop : ags::StopAtEarlierLines(lines, OwnOrigins(lines.size()), Tolerance))
  {
    EXPECT_EQ(stop.line, LineStop::NoLine);
  }
}

TEST(StoppedLines, ACrossingWithinTheToleranceOfAnEndIsNoStop)
{
  const double tolerance = 1e-6;
  // Within the tolerance of the horizontal's far end, of the vertical's start, of the
  // vertical's end; then just beyond it, a stop.
  const std::vector<Segment2> within{ { { 10 - 0.5 * tolerance, -5 }, { 10 - 0.5 * tolerance, 5 } },
    { { 0, 0 }, { 10, 0 } } };
  EXPECT_EQ(ags::StopAtEarlierLines(within, OwnOrigins(2), tolerance)[1].line, LineStop::NoLine);
  const std::vector<Segment2> nearItsStart{ { { 5, -0.5 * tolerance }, { 5, 5 } }, { { 0, 0 }, { 10, 0 } } };
  EXPECT_EQ(ags::StopAtEarlierLines(nearItsStart, OwnOrigins(2), tolerance)[1].line, LineStop::NoLine);
  const std::vector<Segment2> nearItsEnd{ { { 5, -5 }, { 5, 0.5 * tolerance } }, { { 0, 0 }, { 10, 0 } } };
  EXPECT_EQ(ags::StopAtEarlierLines(nearItsEnd, OwnOrigins(2), tolerance)[1].line, LineStop::NoLine);
  const std::vector<Segment2> beyond{ { { 10 - 2 * tolerance, -5 }, { 10 - 2 * tolerance, 5 } },
    { { 0, 0 }, { 10, 0 } } };
  EXPECT_EQ(ags::StopAtEarlierLines(beyond, OwnOrigins(2), tolerance)[1].line, 0u);
}

TEST(StoppedLines, TheOtherExtensionOfTheSameVertexIsNoStop)
{
  const std::vector<Segment2> lines{ { { 0, 0 }, { 10, 0 } }, { { 5, -5 }, { 5, 5 } } };
  EXPECT_EQ(ags::StopAtEarlierLines(lines, { 7, 7 }, Tolerance)[1].line, LineStop::NoLine);
  EXPECT_EQ(ags::StopAtEarlierLines(lines, { 7, 8 }, Tolerance)[1].line, 0u);
}

TEST(StoppedLines, CrossingsWithinTheToleranceOfEachOtherKeepTheFullGridsOrder)
{
  // Two lines of one vertex (they do not stop each other) and a third through the point
  // where they cross; the second's box starts rows lower in the grid of the full lines
  // (400 short lines far off make its cells 5 wide), so that grid reported it first, and
  // the third line stopped on it, not on the first.
  std::vector<Segment2> lines{ { { 19, -2 }, { 25, 10 } }, { { 25, -15 }, { 15, 15 } }, { { 0, -20 }, { 40, 20 } } };
  std::vector<std::size_t> origins{ 0, 0, 1 };
  for (int k = 0; k < 400; ++k)
  {
    const Point2 a{ -50.0 + 0.25 * k, 45.0 + 0.0125 * k };
    lines.push_back({ a, { a.x + 0.1, a.y } });
    origins.push_back(2 + static_cast<std::size_t>(k));
  }
  const std::vector<LineStop> expected = EveryEarlierLine(lines, origins, Tolerance);
  ASSERT_EQ(expected[2].line, 1u);
  ExpectSameStops(ags::StopAtEarlierLines(lines, origins, Tolerance), expected);
  // Collinear overlapping lines (they do not cross) that a fourth line crosses at one point.
  const std::vector<Segment2> collinear{ { { 0, 0 }, { 40, 0 } }, { { 38, 0 }, { 2, 0 } },
    { { 20, 30 }, { 20, -30 } } };
  const std::vector<LineStop> stops = ags::StopAtEarlierLines(collinear, OwnOrigins(3), Tolerance);
  EXPECT_EQ(stops[2].line, 0u);
  ExpectSameStops(stops, EveryEarlierLine(collinear, OwnOrigins(3), Tolerance));
}

/// The dent diagram's extensions of bench/Slanted.h's star: the edges at each foot (reflex)
/// extended across the core to the circle of the feet, two of each foot (its origin).
std::vector<Segment2> StarExtensions(std::size_t spikes, std::vector<std::size_t>& origins)
{
  constexpr double Width = 20.0;
  const double n = static_cast<double>(spikes);
  const double inner = n * Width / (2.0 * ags::Pi);
  std::vector<Segment2> lines;
  for (std::size_t i = 0; i < spikes; ++i)
  {
    const double foot = 2.0 * ags::Pi * static_cast<double>(i) / n;
    const Point2 p{ inner * std::cos(foot), inner * std::sin(foot) };
    for (const double tip : { foot - ags::Pi / n, foot + ags::Pi / n })
    {
      const Point2 inward = p - Point2{ (inner + Width) * std::cos(tip), (inner + Width) * std::sin(tip) };
      const Point2 u = (1.0 / ags::Length(inward)) * inward;
      lines.push_back({ p, p + (-2.0 * ags::Dot(p, u)) * u });
      origins.push_back(i);
    }
  }
  return lines;
}

TEST(StoppedLines, AStarsExtensionsStopAsWhenEveryEarlierLineIsVisited)
{
  std::vector<std::size_t> origins;
  const std::vector<Segment2> lines = StarExtensions(3000, origins);
  const double tolerance = 1e-9 * ags::Length(lines.front().b - lines.front().a);
  const std::vector<LineStop> expected = EveryEarlierLine(lines, origins, tolerance);
  std::size_t stoppedLines = 0;
  for (const LineStop& stop : expected)
  {
    stoppedLines += stop.line != LineStop::NoLine ? 1 : 0;
  }
  EXPECT_GT(stoppedLines, lines.size() / 2);
  ExpectSameStops(ags::StopAtEarlierLines(lines, origins, tolerance), expected);
}

/// The pairs of `pairs` whose segments meet (exactly).
std::vector<std::pair<std::size_t, std::size_t>> Meeting(
  const std::vector<Segment2>& segments, const std::vector<std::pair<std::size_t, std::size_t>>& pairs)
{
  std::vector<std::pair<std::size_t, std::size_t>> meeting;
  for (const auto& [i, j] : pairs)
  {
    if (ags::SegmentsMeet(segments[i], segments[j]))
    {
      meeting.emplace_back(i, j);
    }
  }
  return meeting;
}

TEST(StoppedLines, PairTheLinesAsStoppedThatMeetOnTheWay)
{
  // A star's extensions (shared starts, ends on earlier lines), and random segments with a
  // tolerance that leaves crossings near their ends in place: every pair of lines that
  // meet as stopped is among the pairs, once, earlier line first, by later line.
  std::vector<std::size_t> starOrigins;
  const std::vector<Segment2> star = StarExtensions(500, starOrigins);
  std::mt19937 random(5);
  std::uniform_real_distribution<double> coordinate(0.0, 100.0);
  std::vector<Segment2> crossing;
  for (int k = 0; k < 300; ++k)
  {
    crossing.push_back({ { coordinate(random), coordinate(random) }, { coordinate(random), coordinate(random) } });
  }
  const struct
  {
    const std::vector<Segment2>& lines;
    std::vector<std::size_t> origins;
    double tolerance;
  } cases[] = { { star, starOrigins, 1e-9 * ags::Length(star.front().b - star.front().a) },
    { crossing, OwnOrigins(crossing.size()), 3.0 } };
  for (const auto& c : cases)
  {
    std::vector<std::pair<std::size_t, std::size_t>> pairs;
    const std::vector<LineStop> stops = ags::StopAtEarlierLines(c.lines, c.origins, c.tolerance, &pairs);
    std::vector<Segment2> stopped = c.lines;
    for (std::size_t i = 0; i < stopped.size(); ++i)
    {
      stopped[i].b = stopped[i].a + stops[i].fraction * (stopped[i].b - stopped[i].a);
    }
    std::vector<std::pair<std::size_t, std::size_t>> meeting;
    std::size_t crossings = 0;
    for (std::size_t i = 0; i < stopped.size(); ++i)
    {
      for (std::size_t j = 0; j < i; ++j)
      {
        if (ags::SegmentsMeet(stopped[i], stopped[j]))
        {
          meeting.emplace_back(j, i);
          crossings += ags::SegmentsCross(stopped[i], stopped[j]) ? 1 : 0;
        }
      }
    }
    EXPECT_GT(meeting.size(), stopped.size() / 2);
    EXPECT_TRUE(std::is_sorted(pairs.begin(), pairs.end(),
      [](const auto& a, const auto& b) { return std::tie(a.second, a.first) < std::tie(b.second, b.first); }));
    EXPECT_EQ(std::adjacent_find(pairs.begin(), pairs.end()), pairs.end());
    std::vector<std::pair<std::size_t, std::size_t>> pairsThatMeet;
    for (const auto& [j, i] : pairs)
    {
      EXPECT_LT(j, i);
      if (ags::SegmentsMeet(stopped[i], stopped[j]))
      {
        pairsThatMeet.emplace_back(j, i);
      }
    }
    EXPECT_EQ(pairsThatMeet, meeting);
    if (&c.lines == &crossing)
    {
      EXPECT_GT(crossings, 10u); // crossings near the ends are kept
    }
  }
}

TEST(MeetingPairs, AreThePairsOfBoxesThatMeetWhoseSegmentsMayMeet)
{
  // A star's extensions as stopped (ends on earlier lines, shared ends, within rounding),
  // and random slanted segments that cross.
  std::vector<std::size_t> origins;
  std::vector<Segment2> stopped = StarExtensions(500, origins);
  const double tolerance = 1e-9 * ags::Length(stopped.front().b - stopped.front().a);
  const std::vector<LineStop> stops = ags::StopAtEarlierLines(stopped, origins, tolerance);
  for (std::size_t i = 0; i < stopped.size(); ++i)
  {
    stopped[i].b = stopped[i].a + stops[i].fraction * (stopped[i].b - stopped[i].a);
  }
  std::mt19937 random(11);
  std::uniform_real_distribution<double> coordinate(0.0, 100.0);
  std::vector<Segment2> crossing;
  for (int k = 0; k < 500; ++k)
  {
    crossing.push_back({ { coordinate(random), coordinate(random) }, { coordinate(random), coordinate(random) } });
  }
  for (const std::vector<Segment2>& segments : { stopped, crossing })
  {
    const auto boxPairs = ags::BoxPairs(segments);
    const auto meetingPairs = ags::MeetingPairs(segments, 1);
    EXPECT_TRUE(std::includes(boxPairs.begin(), boxPairs.end(), meetingPairs.begin(), meetingPairs.end()));
    EXPECT_LT(meetingPairs.size(), boxPairs.size());
    const auto meeting = Meeting(segments, boxPairs);
    EXPECT_GT(meeting.size(), segments.size() / 2);
    EXPECT_EQ(Meeting(segments, meetingPairs), meeting);
  }
}

TEST(MeetingPairs, DoNotDependOnTheThreads)
{
  // Enough segments for three threads (a few thousand each): a star's stopped extensions.
  std::vector<std::size_t> origins;
  std::vector<Segment2> stopped = StarExtensions(7000, origins);
  const std::vector<LineStop> stops =
    ags::StopAtEarlierLines(stopped, origins, 1e-9 * ags::Length(stopped.front().b - stopped.front().a));
  for (std::size_t i = 0; i < stopped.size(); ++i)
  {
    stopped[i].b = stopped[i].a + stops[i].fraction * (stopped[i].b - stopped[i].a);
  }
  const auto onOne = ags::MeetingPairs(stopped, 1);
  EXPECT_GT(onOne.size(), stopped.size() / 2);
  EXPECT_EQ(ags::MeetingPairs(stopped, 3), onOne);
}

} // namespace
