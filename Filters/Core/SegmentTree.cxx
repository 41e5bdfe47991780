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
  if (last - first <= LeafSize)
  {
    this->Nodes[node].first = first;
    this->Nodes[node].count = last - first;
    return;
  }
  // Halve at the median of the box centres along the longer side.
  const bool alongX = high.x - low.x >= high.y - low.y;
  const std::uint32_t middle = first + (last - first) / 2;
  std::nth_element(this->Order.begin() + first, this->Order.begin() + middle, this->Order.begin() + last,
    [&](std::uint32_t i, std::uint32_t j) {
      const Segment2& a = this->Boxes[i];
      const Segment2& b = this->Boxes[j];
      return alongX ? a.a.x + a.b.x < b.a.x + b.b.x : a.a.y + a.b.y < b.a.y + b.b.y;
    });
  const auto left = static_cast<std::uint32_t>(this->Nodes.size());
  this->Nodes[node].left = left;
  this->Nodes.emplace_back();
  this->Nodes.emplace_back();
  this->Build(left, first, middle);
  this->Build(left + 1, middle, last);
}

} // namespace ags
