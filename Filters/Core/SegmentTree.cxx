// SPDX-License-Identifier: GPL-3.0-or-later
#include "SegmentTree.h"

#include <algorithm>
#include <numeric>

namespace ags
{
namespace
{
constexpr std::uint32_t LeafSize = 4;
}

SegmentTree::SegmentTree(const std::vector<Segment2>& segments)
{
  this->Boxes.reserve(segments.size());
  for (const Segment2& s : segments)
  {
    this->Boxes.push_back({ { std::min(s.a.x, s.b.x), std::min(s.a.y, s.b.y) },
      { std::max(s.a.x, s.b.x), std::max(s.a.y, s.b.y) } });
  }
  this->Order.resize(segments.size());
  std::iota(this->Order.begin(), this->Order.end(), 0u);
  if (segments.empty())
  {
    return;
  }
  this->Nodes.reserve(2 * segments.size() / LeafSize + 2);
  this->Nodes.emplace_back();
  this->Build(0, 0, static_cast<std::uint32_t>(segments.size()));
}

void SegmentTree::Build(std::uint32_t node, std::uint32_t first, std::uint32_t last)
{
  if (last - first <= LeafSize)
  {
    Point2 low{ HUGE_VAL, HUGE_VAL };
    Point2 high{ -HUGE_VAL, -HUGE_VAL };
    for (std::uint32_t k = first; k < last; ++k)
    {
      const Segment2& box = this->Boxes[this->Order[k]];
      low = { std::min(low.x, box.a.x), std::min(low.y, box.a.y) };
      high = { std::max(high.x, box.b.x), std::max(high.y, box.b.y) };
    }
    this->Nodes[node].low = low;
    this->Nodes[node].high = high;
    this->Nodes[node].first = first;
    this->Nodes[node].count = last - first;
    return;
  }
  // Halved in index order: a boundary's segments come loop by loop, each next to the one
  // before, so a run of them is a compact piece of the boundary, and the tree is built in
  // O(n), boxes bottom up, where median splits cost O(n log n) (a tenth of stage 2 on a
  // staircase of 16,000 steps).
  const std::uint32_t middle = first + (last - first) / 2;
  const auto left = static_cast<std::uint32_t>(this->Nodes.size());
  this->Nodes[node].left = left;
  this->Nodes.emplace_back();
  this->Nodes.emplace_back();
  this->Build(left, first, middle);
  this->Build(left + 1, middle, last);
  const Node& a = this->Nodes[left];
  const Node& b = this->Nodes[left + 1];
  this->Nodes[node].low = { std::min(a.low.x, b.low.x), std::min(a.low.y, b.low.y) };
  this->Nodes[node].high = { std::max(a.high.x, b.high.x), std::max(a.high.y, b.high.y) };
}

} // namespace ags
