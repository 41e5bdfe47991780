// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file SegmentTree.h
 * @brief A bounding-box hierarchy over a face's boundary segments, walked nearest box first
 * from a point: the nearest-candidate search of stage 2 visits what lies within its reach
 * and in its sector, not every grid cell of a box that grows with the square of the reach.
 */
#ifndef ags_SegmentTree_h
#define ags_SegmentTree_h

#include "SegmentGrid.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <queue>
#include <vector>

namespace ags
{

class SegmentTree
{
public:
  static constexpr std::size_t NoSegment = static_cast<std::size_t>(-1);

  explicit SegmentTree(const std::vector<Segment2>& segments);

  /// A walk from one point, nearest first: each call of Next gives the next segment whose
  /// bounding box lies within `reach` of the point, in increasing order of that distance,
  /// among the subtrees and segments whose box `keep(low, high)` accepts. A later call may
  /// reach farther. One cursor per thread; Reset reuses its memory.
  class Cursor
  {
  public:
    explicit Cursor(const SegmentTree& tree)
      : Tree(tree)
    {
    }
    void Reset(Point2 from)
    {
      this->From = from;
      this->Heap = {};
      if (!this->Tree.Nodes.empty())
      {
        this->Push(0);
      }
    }
    template <typename Keep>
    std::size_t Next(double reach, Keep&& keep)
    {
      while (!this->Heap.empty() && this->Heap.top().distance <= reach)
      {
        const Item item = this->Heap.top();
        this->Heap.pop();
        if (item.isSegment)
        {
          return item.index;
        }
        const Node& node = this->Tree.Nodes[item.index];
        if (!keep(node.low, node.high))
        {
          continue;
        }
        if (node.count == 0)
        {
          this->Push(node.left);
          this->Push(node.left + 1);
          continue;
        }
        for (std::uint32_t k = node.first; k < node.first + node.count; ++k)
        {
          const std::uint32_t s = this->Tree.Order[k];
          const Segment2& box = this->Tree.Boxes[s];
          if (keep(box.a, box.b))
          {
            this->Heap.push({ BoxDistance(box.a, box.b), s, true });
          }
        }
      }
      return NoSegment;
    }

  private:
    struct Item
    {
      double distance;
      std::uint32_t index;
      bool isSegment;
      bool operator>(const Item& o) const { return this->distance > o.distance; }
    };
    double BoxDistance(Point2 low, Point2 high) const
    {
      const double dx = std::max({ low.x - this->From.x, 0.0, this->From.x - high.x });
      const double dy = std::max({ low.y - this->From.y, 0.0, this->From.y - high.y });
      return std::sqrt(dx * dx + dy * dy);
    }
    void Push(std::uint32_t node)
    {
      const Node& n = this->Tree.Nodes[node];
      this->Heap.push({ this->BoxDistance(n.low, n.high), node, false });
    }
    const SegmentTree& Tree;
    Point2 From;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> Heap;
  };

private:
  struct Node
  {
    Point2 low;
    Point2 high;
    std::uint32_t first = 0; ///< leaves: their segments are Order[first, first + count)
    std::uint32_t count = 0; ///< 0 for inner nodes, whose children are left and left + 1
    std::uint32_t left = 0;
  };
  void Build(std::uint32_t node, std::uint32_t first, std::uint32_t last);
  std::vector<Segment2> Boxes; ///< each segment's bounding box, from corner a to corner b
  std::vector<std::uint32_t> Order;
  std::vector<Node> Nodes;
};

} // namespace ags

#endif
