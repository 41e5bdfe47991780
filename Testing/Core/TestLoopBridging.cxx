// SPDX-License-Identifier: GPL-3.0-or-later
// JoinLoops (paper 5.5): bridges join the holes that no split line joins, crossing and
// touching no split line, decided by exact predicates.
#include "CoreTestShapes.h"
#include "FaceBoundary.h"
#include "LoopBridging.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>
#include <vector>

namespace
{
using namespace agstest;
using ags::Point2;

/// A stage-1 loop through exactly these nodes (a corner at each of `corners`), with the
/// interior angle of each on the face side (outer loops counter-clockwise, holes clockwise).
ags::MarkedLoop LoopThrough(const Outline& nodes, bool isHole, const std::vector<std::size_t>& corners = {})
{
  ags::MarkedLoop loop;
  loop.isHole = isHole;
  for (std::size_t i = 0; i < nodes.size(); ++i)
  {
    ags::BoundaryNode node;
    node.position = nodes[i];
    node.interiorAngle = ags::CounterClockwiseAngle(
      nodes[(i + 1) % nodes.size()] - nodes[i], nodes[(i + nodes.size() - 1) % nodes.size()] - nodes[i]);
    if (std::find(corners.begin(), corners.end(), i) != corners.end())
    {
      node.kind = ags::VertexKind::Corner;
    }
    loop.nodes.push_back(node);
  }
  return loop;
}

/// The outer loop [0, side]^2, counter-clockwise, with a node at every whole number.
ags::MarkedLoop Square(int side)
{
  Outline outer;
  for (int k = 0; k < 4 * side; ++k)
  {
    const int edge = k / side;
    const double s = k % side;
    outer.push_back(edge == 0 ? Point2{ s, 0 } : edge == 1 ? Point2{ 1.0 * side, s }
        : edge == 2                                  ? Point2{ side - s, 1.0 * side }
                                                     : Point2{ 0, side - s });
  }
  const std::size_t n = static_cast<std::size_t>(side);
  return LoopThrough(outer, false, { 0, n, 2 * n, 3 * n });
}

/// A clockwise octagon-like round hole from its lowest node (x, low) to its highest (x, high).
Outline RoundHole(double x, double low, double high)
{
  const double r = 0.5 * (high - low);
  const double c = low + r;
  const double d = r * std::sqrt(0.5);
  return { { x, low }, { x - d, c - d }, { x - r, c }, { x - d, c + d }, { x, high }, { x + d, c + d },
    { x + r, c }, { x + d, c - d } };
}

TEST(JoinLoops, BridgesCollinearButApartDoNotBlockEachOther)
{
  // The square [0, 40]^2 with nodes at whole numbers, and two small round holes one above
  // the other on x = 20: the lower one's best bridge runs down to (20, 0), the best bridge
  // between them from (20, 3) up to (20, 3.5), on the same line and in the same cells of
  // the bridge search (4 element sizes), but 1 apart.
  ags::MarkedFace face;
  face.loops = { Square(40), LoopThrough(RoundHole(20, 2, 3), true),
    LoopThrough(RoundHole(20, 3.5, 5), true) };
  ags::NotchDiagramOptions options;
  options.elementSize = 1.0;
  const ags::FaceBoundary boundary(face, {}, {});
  const std::vector<ags::SplitLine> bridges = ags::JoinLoops(boundary, options, {});
  ASSERT_EQ(bridges.size(), 2u);
  std::vector<std::pair<double, double>> spans; // y from, to: every bridge on x = 20
  for (const ags::SplitLine& bridge : bridges)
  {
    EXPECT_EQ(bridge.start.x, 20.0);
    EXPECT_EQ(bridge.end.x, 20.0);
    spans.emplace_back(std::min(bridge.start.y, bridge.end.y), std::max(bridge.start.y, bridge.end.y));
  }
  std::sort(spans.begin(), spans.end());
  EXPECT_EQ(spans, (std::vector<std::pair<double, double>>{ { 0.0, 2.0 }, { 3.0, 3.5 } }));
}

TEST(JoinLoops, AGroupOfHolesFarFromTheOuterLoopReachesIt)
{
  // A 3 x 3 block of small round holes 10 apart in the middle of the square [0, 200]^2:
  // the first round joins them to each other, and a later one must look past the block's
  // own holes, which are all nearer than the outer loop (about 85 away) and would be every
  // candidate a hole kept.
  ags::MarkedFace face;
  face.loops = { Square(200) };
  for (const double x : { 90.0, 100.0, 110.0 })
  {
    for (const double y : { 90.0, 100.0, 110.0 })
    {
      face.loops.push_back(LoopThrough(RoundHole(x, y - 2.0, y + 2.0), true));
    }
  }
  ags::NotchDiagramOptions options;
  options.elementSize = 1.0;
  const ags::FaceBoundary boundary(face, {}, {});
  const std::vector<ags::SplitLine> bridges = ags::JoinLoops(boundary, options, {});
  ASSERT_EQ(bridges.size(), 9u);
  std::vector<std::size_t> group(face.loops.size());
  std::iota(group.begin(), group.end(), 0);
  const auto find = [&](std::size_t l) {
    while (group[l] != l)
    {
      l = group[l];
    }
    return l;
  };
  std::size_t toOuter = 0;
  for (const ags::SplitLine& bridge : bridges)
  {
    group[find(bridge.from.loop)] = find(bridge.to.loop);
    toOuter += bridge.from.loop == 0 || bridge.to.loop == 0 ? 1 : 0;
  }
  for (std::size_t l = 1; l < face.loops.size(); ++l)
  {
    EXPECT_EQ(find(l), find(0)) << "hole loop " << l;
  }
  EXPECT_EQ(toOuter, 1u);
}

} // namespace
