// SPDX-License-Identifier: GPL-3.0-or-later
#include "SegmentTree.h"

#include <algorithm>
#include <numeric>

namespace ags
{
namespace
{
// Segments per leaf: 16 walked faster than 4 or 8 (skyline 10^5: 0.30 s against 0.37 and 0.33;
// staircase and plate with holes within 3 %), with a quarter of the nodes.
constexpr std::uint32_t LeafSize = 16;
// Below this depth boxes are cut at their middle, deeper at the median: the depth stays
// within MiddleCutDepth + log2 of the segments, inside the walks' fixed stacks.
constexpr std::uint32_t MiddleCutDepth = 48;
// Segments between checkpoints at least: a subtree of them takes a few ms to build.
constexpr std::uint32_t CheckpointSegments = 1u << 15;
}

SegmentTree::SegmentTree(const std::vector<Segment2>& segments, const Checkpoint& checkpoint)
{
  this->Boxes.reserve(segments.size());
  for (const Segment2& s : segments)
  {
    this->Boxes.push_back(BoxOf(s));
  }
  this->Order.resize(segments.size());
  std::iota(this->Order.begin(), this->Order.end(), 0u);
  if (segments.empty())
  {
    return;
  }
  this->Nodes.reserve(2 * segments.size() / LeafSize + 2);
  this->Nodes.emplace_back();
  this->Build(0, 0, static_cast<std::uint32_t>(segments.size()), 0, checkpoint);
  this->PlaceOf.resize(segments.size());
  for (std::uint32_t k = 0; k < this->Order.size(); ++k)
  {
    this->PlaceOf[this->Order[k]] = k;
  }
}

void SegmentTree::Build(std::uint32_t node, std::uint32_t first, std::uint32_t last, std::uint32_t depth,
  const Checkpoint& checkpoint)
{
  // The box, and the extent of the box centres that the cut below needs, in one pass (the
  // boxes are read through Order, out of place: the pass costs its memory reads).
  Point2 low{ HUGE_VAL, HUGE_VAL };
  Point2 high{ -HUGE_VAL, -HUGE_VAL };
  Point2 centreLow{ HUGE_VAL, HUGE_VAL };
  Point2 centreHigh{ -HUGE_VAL, -HUGE_VAL };
  for (std::uint32_t k = first; k < last; ++k)
  {
    const Segment2& box = this->Boxes[this->Order[k]];
    low = { std::min(low.x, box.a.x), std::min(low.y, box.a.y) };
    high = { std::max(high.x, box.b.x), std::max(high.y, box.b.y) };
    const Point2 centre{ box.a.x + box.b.x, box.a.y + box.b.y }; // doubled, as compared below
    centreLow = { std::min(centreLow.x, centre.x), std::min(centreLow.y, centre.y) };
    centreHigh = { std::max(centreHigh.x, centre.x), std::max(centreHigh.y, centre.y) };
  }
  this->Nodes[node].low = low;
  this->Nodes[node].high = high;
  this->Nodes[node].first = first;
  if (last - first <= LeafSize)
  {
    this->Nodes[node].count = last - first;
    return;
  }
  // Cut the longer side of the box centres' extent at its middle, not at the median centre:
  // where a dense loop (a round plate's rim of 10^5 segments) shares a box with sparse ones
  // (its holes), the median follows the dense loop and leaves the sparse ones in boxes as
  // large as the plate for many levels. The median stays the fallback where the middle
  // would leave a side empty, and deep down (a tiny feature far from the rest may need
  // many middle cuts).
  const bool alongX = centreHigh.x - centreLow.x >= centreHigh.y - centreLow.y;
  const auto doubledCentre = [&](std::uint32_t i) {
    const Segment2& box = this->Boxes[i];
    return alongX ? box.a.x + box.b.x : box.a.y + box.b.y;
  };
  const double cut = alongX ? 0.5 * (centreLow.x + centreHigh.x) : 0.5 * (centreLow.y + centreHigh.y);
  auto middle = depth < MiddleCutDepth
    ? static_cast<std::uint32_t>(std::partition(this->Order.begin() + first, this->Order.begin() + last,
                                   [&](std::uint32_t i) { return doubledCentre(i) < cut; }) -
        this->Order.begin())
    : first;
  if (middle == first || middle == last)
  {
    middle = first + (last - first) / 2;
    std::nth_element(this->Order.begin() + first, this->Order.begin() + middle, this->Order.begin() + last,
      [&](std::uint32_t i, std::uint32_t j) { return doubledCentre(i) < doubledCentre(j); });
  }
  const auto left = static_cast<std::uint32_t>(this->Nodes.size());
  this->Nodes[node].left = left;
  this->Nodes.emplace_back();
  this->Nodes.emplace_back();
  this->Build(left, first, middle, depth + 1, checkpoint);
  this->Build(left + 1, middle, last, depth + 1, checkpoint);
  // Subtrees are built in the order of Order: the segments up to `last` are placed.
  if (checkpoint && last - first >= CheckpointSegments)
  {
    checkpoint(static_cast<double>(last) / static_cast<double>(this->Order.size()));
  }
}

} // namespace ags
