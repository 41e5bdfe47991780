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
      this->Heap.clear();
      if (!this->Tree.Nodes.empty())
      {
        this->Push(0, false);
      }
    }
    template <typename Keep>
    std::size_t Next(double reach, Keep&& keep)
    {
      while (!this->Heap.empty() && this->Heap.front().distance <= reach)
      {
        std::pop_heap(this->Heap.begin(), this->Heap.end(), std::greater<Item>());
        const Item item = this->Heap.back();
        this->Heap.pop_back();
        if (item.isSegment)
        {
          return item.index;
        }
        const Node& node = this->Tree.Nodes[item.index];
        if (!item.kept && !keep(node.low, node.high))
        {
          continue;
        }
        if (node.count == 0)
        {
          // Children `keep` refuses never enter the heap: most of a search's boxes.
          for (const std::uint32_t child : { node.left, node.left + 1 })
          {
            const Node& c = this->Tree.Nodes[child];
            if (keep(c.low, c.high))
            {
              this->Push(child, true);
            }
          }
          continue;
        }
        for (std::uint32_t k = node.first; k < node.first + node.count; ++k)
        {
          const std::uint32_t s = this->Tree.Order[k];
          const Segment2& box = this->Tree.Boxes[s];
          if (keep(box.a, box.b))
          {
            this->Heap.push_back({ BoxDistance(box.a, box.b), s, true, true });
            std::push_heap(this->Heap.begin(), this->Heap.end(), std::greater<Item>());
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
      bool kept; ///< `keep` accepted its box when it was pushed
      bool operator>(const Item& o) const { return this->distance > o.distance; }
    };
    double BoxDistance(Point2 low, Point2 high) const
    {
      const double dx = std::max({ low.x - this->From.x, 0.0, this->From.x - high.x });
      const double dy = std::max({ low.y - this->From.y, 0.0, this->From.y - high.y });
      return std::sqrt(dx * dx + dy * dy);
    }
    void Push(std::uint32_t node, bool kept)
    {
      const Node& n = this->Tree.Nodes[node];
      this->Heap.push_back({ this->BoxDistance(n.low, n.high), node, false, kept });
      std::push_heap(this->Heap.begin(), this->Heap.end(), std::greater<Item>());
    }
    const SegmentTree& Tree;
    Point2 From;
    std::vector<Item> Heap; ///< a min-heap by distance (std::push_heap), its memory kept by Reset
  };

  /// Whether `test(i)` holds for a segment whose closed bounding box meets the box
  /// [low, high]; stops at the first. Safe to call from several threads at once.
  template <typename Test>
  bool AnyInBox(Point2 low, Point2 high, Test&& test) const
  {
    return this->Any([&](Point2 boxLow, Point2 boxHigh) { return BoxesMeet(boxLow, boxHigh, low, high); }, test);
  }

  /// Whether `test(i)` holds for a segment that may meet the closed segment [a, b]: its
  /// bounding box meets the segment's, and it does not lie wholly on one side of the
  /// segment's line (with a margin far above rounding). Only the boxes along the segment
  /// are walked: a long line past a dense boundary (a staircase's) meets a few of them.
  template <typename Test>
  bool AnyNearSegment(Point2 a, Point2 b, Test&& test) const
  {
    const Point2 low{ std::min(a.x, b.x), std::min(a.y, b.y) };
    const Point2 high{ std::max(a.x, b.x), std::max(a.y, b.y) };
    const Point2 d = b - a;
    const double scale = std::fabs(d.x) + std::fabs(d.y);
    const auto mayMeet = [&](Point2 boxLow, Point2 boxHigh) {
      if (!BoxesMeet(boxLow, boxHigh, low, high))
      {
        return false;
      }
      int below = 0;
      int above = 0;
      for (const Point2 corner : { boxLow, boxHigh, Point2{ boxLow.x, boxHigh.y }, Point2{ boxHigh.x, boxLow.y } })
      {
        const Point2 off = corner - a;
        const double side = Cross(d, off);
        const double margin = 1e-9 * scale * (std::fabs(off.x) + std::fabs(off.y) + scale);
        below += side < -margin ? 1 : 0;
        above += side > margin ? 1 : 0;
      }
      return below < 4 && above < 4;
    };
    return this->Any(mayMeet, test);
  }

private:
  static bool BoxesMeet(Point2 lowA, Point2 highA, Point2 lowB, Point2 highB)
  {
    return highA.x >= lowB.x && lowA.x <= highB.x && highA.y >= lowB.y && lowA.y <= highB.y;
  }
  /// Depth first through the boxes `enter(low, high)` accepts, to the segments in them.
  template <typename Enter, typename Test>
  bool Any(Enter&& enter, Test&& test) const
  {
    if (this->Nodes.empty())
    {
      return false;
    }
    std::uint32_t stack[64];
    std::size_t top = 0;
    stack[top++] = 0;
    while (top > 0)
    {
      const Node& node = this->Nodes[stack[--top]];
      if (!enter(node.low, node.high))
      {
        continue;
      }
      if (node.count == 0)
      {
        stack[top++] = node.left;
        stack[top++] = node.left + 1;
        continue;
      }
      for (std::uint32_t k = node.first; k < node.first + node.count; ++k)
      {
        const std::uint32_t s = this->Order[k];
        if (enter(this->Boxes[s].a, this->Boxes[s].b) && test(static_cast<std::size_t>(s)))
        {
          return true;
        }
      }
    }
    return false;
  }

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
