// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file SegmentTree.h
 * @brief A bounding-box hierarchy over a face's boundary segments, walked nearest box first
 * from a point: the nearest-candidate search of stage 2 visits what lies within its reach
 * and in its sector, not every grid cell of a box that grows with the square of the reach.
 */
#ifndef ags_SegmentTree_h
#define ags_SegmentTree_h

#include "Progress.h"
#include "SegmentGrid.h"
#include "Threads.h"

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

  /// Where the far ends a segment may give a search lie, and what bounds their cost from
  /// below, merged over each subtree so that the search can skip a whole subtree that
  /// cannot beat its best line.
  struct Reach
  {
    Point2 low{ HUGE_VAL, HUGE_VAL }; ///< a box holding every far end the segments may give
    Point2 high{ -HUGE_VAL, -HUGE_VAL };
    double endTermFloor = HUGE_VAL; ///< the least angle term at a node among those ends
    std::uint64_t normals = 0;      ///< the directions of the segments' normals (DirectionBit)
    void Merge(const Reach& o)
    {
      this->low = { std::min(this->low.x, o.low.x), std::min(this->low.y, o.low.y) };
      this->high = { std::max(this->high.x, o.high.x), std::max(this->high.y, o.high.y) };
      this->endTermFloor = std::min(this->endTermFloor, o.endTermFloor);
      this->normals |= o.normals;
    }
  };

  /// `checkpoint` (optional) is called with the fraction of the segments placed, after every
  /// few 10^4 of them. The build is serial: building the subtrees side by side was tried,
  /// and the nodes of one of them, a temporary copy, left a hole in the heap that raised the
  /// peak of stages 2 and 3 by 4-7 MiB at 10^6 vertices.
  explicit SegmentTree(const std::vector<Segment2>& segments, const Checkpoint& checkpoint = {});
  /// Merges each subtree's Reach from `reachOf(s)` of its segments, the leaves' on `threads`
  /// threads (reachOf is called from all of them; `checkpoint` from the calling one).
  template <typename ReachOf>
  void AddReaches(ReachOf&& reachOf, const Checkpoint& checkpoint, std::size_t threads)
  {
    this->Reaches.resize(this->Nodes.size());
    // The leaves' on the threads (the segments' reaches are most of the work), then the
    // inner nodes': children come after their parent, so merged from the last node back.
    ForEachChunk(this->Nodes.size(), threads, [&](std::size_t chunk, std::size_t first, std::size_t last) {
      for (std::size_t n = first; n < last; ++n)
      {
        if (chunk == 0 && checkpoint && n % CheckpointNodes == 0)
        {
          checkpoint(1.0);
        }
        const Node& node = this->Nodes[n];
        for (std::uint32_t k = node.first; k < node.first + node.count; ++k)
        {
          this->Reaches[n].Merge(reachOf(static_cast<std::size_t>(this->Order[k])));
        }
      }
    });
    for (std::size_t n = this->Nodes.size(); n-- > 0;)
    {
      const Node& node = this->Nodes[n];
      if (node.count == 0)
      {
        this->Reaches[n] = this->Reaches[node.left];
        this->Reaches[n].Merge(this->Reaches[node.left + 1]);
      }
    }
  }

  static double DistanceToBox(Point2 p, Point2 low, Point2 high)
  {
    const double dx = std::max({ low.x - p.x, 0.0, p.x - high.x });
    const double dy = std::max({ low.y - p.y, 0.0, p.y - high.y });
    return std::sqrt(dx * dx + dy * dy);
  }

  /// The bit of a line's direction `d` among 64 equal sectors of pseudo-angle over a
  /// half-turn (a line and its reverse share one).
  static std::uint64_t DirectionBit(Point2 d)
  {
    return std::uint64_t{ 1 } << SectorOf(HalfTurnOf(PseudoAngle({ 1.0, 0.0 }, d)));
  }
  /// The bits of every line direction from `from` to a point of the box [low, high], and
  /// of the sectors beside them (a margin far above rounding); all of them when the box
  /// holds `from`.
  static std::uint64_t DirectionsTowardBox(Point2 from, Point2 low, Point2 high)
  {
    if (from.x >= low.x && from.x <= high.x && from.y >= low.y && from.y <= high.y)
    {
      return ~std::uint64_t{ 0 };
    }
    // A box beside the point spans less than a half-turn (pseudo-angle 2): its directions
    // run from the corner turned least from the first corner to the one turned most.
    const Point2 corners[4] = { low - from, high - from, Point2{ low.x, high.y } - from,
      Point2{ high.x, low.y } - from };
    const double reference = PseudoAngle({ 1.0, 0.0 }, corners[0]);
    double least = 0.0;
    double greatest = 0.0;
    for (const Point2& corner : corners)
    {
      double turn = PseudoAngle({ 1.0, 0.0 }, corner) - reference;
      turn = turn > 2.0 ? turn - 4.0 : (turn <= -2.0 ? turn + 4.0 : turn);
      least = std::min(least, turn);
      greatest = std::max(greatest, turn);
    }
    const int first = SectorOf(HalfTurnOf(reference + least + (reference + least < 0.0 ? 4.0 : 0.0))) - 1;
    const int span = static_cast<int>((greatest - least) * 32.0) + 4;
    if (span >= 64)
    {
      return ~std::uint64_t{ 0 };
    }
    const std::uint64_t run = (std::uint64_t{ 1 } << span) - 1;
    const int shift = (first + 64) % 64;
    return shift == 0 ? run : (run << shift) | (run >> (64 - shift));
  }

  /// A walk from one point, nearest first: each call of Next gives the next segment whose
  /// bounding box lies within `reach` of the point, in increasing order of that distance,
  /// among the subtrees and segments whose box `keep(low, high, reach)` accepts (`reach`:
  /// the subtree's Reach, null for a segment or a tree without them). A later call may
  /// reach farther, and after Narrow, subtrees accepted before are tested again when met.
  /// One cursor per thread; Reset reuses its memory.
  ///
  /// The walk starts at the leaf of a segment whose box holds the point: the subtrees on
  /// the way down hold it too, at distance 0, and would be met first; they are entered
  /// without `keep`, which must accept every box holding the point until the first Narrow
  /// (a search from a reflex vertex at its own segment: 16 levels at 10^6 segments that a
  /// walk from the root tested one by one, a third of the cursor's work).
  class Cursor
  {
  public:
    explicit Cursor(const SegmentTree& tree)
      : Tree(tree)
    {
    }
    void Reset(Point2 from, std::size_t segment)
    {
      this->From = from;
      this->Heap.clear();
      this->Epoch = 1;
      if (this->Tree.Nodes.empty())
      {
        return;
      }
      // Left in the heap for `keep` to test when met (keptAt 0: untested).
      this->Tree.BesidePath(segment, [this](std::uint32_t node) { this->Push(node, 0); });
    }
    /// `keep` has become stricter (the search found a better line).
    void Narrow() { ++this->Epoch; }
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
        if (item.keptAt != this->Epoch && !keep(node.low, node.high, this->Tree.ReachOf(item.index)))
        {
          continue;
        }
        if (node.count == 0)
        {
          // Children `keep` refuses never enter the heap: most of a search's boxes.
          for (const std::uint32_t child : { node.left, node.left + 1 })
          {
            const Node& c = this->Tree.Nodes[child];
            if (keep(c.low, c.high, this->Tree.ReachOf(child)))
            {
              this->Push(child, this->Epoch);
            }
          }
          continue;
        }
        for (std::uint32_t k = node.first; k < node.first + node.count; ++k)
        {
          const std::uint32_t s = this->Tree.Order[k];
          const Segment2& box = this->Tree.Boxes[s];
          if (keep(box.a, box.b, static_cast<const Reach*>(nullptr)))
          {
            this->Heap.push_back({ BoxDistance(box.a, box.b), s, this->Epoch, true });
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
      std::uint16_t keptAt; ///< the Epoch at which `keep` accepted its box (0: not tested)
      bool isSegment;
      bool operator>(const Item& o) const { return this->distance > o.distance; }
    };
    double BoxDistance(Point2 low, Point2 high) const { return DistanceToBox(this->From, low, high); }
    void Push(std::uint32_t node, std::uint16_t keptAt)
    {
      const Node& n = this->Tree.Nodes[node];
      this->Heap.push_back({ this->BoxDistance(n.low, n.high), node, keptAt, false });
      std::push_heap(this->Heap.begin(), this->Heap.end(), std::greater<Item>());
    }
    const SegmentTree& Tree;
    Point2 From;
    std::uint16_t Epoch = 1; ///< counts the Narrow calls since Reset, from 1
    std::vector<Item> Heap; ///< a min-heap by distance (std::push_heap), its memory kept by Reset
  };

  /// Whether `test(i)` holds for a segment whose closed bounding box meets the box
  /// [low, high]; stops at the first. Safe to call from several threads at once.
  template <typename Test>
  bool AnyInBox(Point2 low, Point2 high, Test&& test) const
  {
    return this->Any([&](Point2 boxLow, Point2 boxHigh) { return BoxesMeet(boxLow, boxHigh, low, high); }, test);
  }

  /// Whether `test(i)` holds for a segment whose bounding box `enter(low, high)` accepts,
  /// as it accepts the box of every subtree down to it; depth first, in no particular order,
  /// stopping at the first. Safe to call from several threads at once.
  template <typename Enter, typename Test>
  bool Any(Enter&& enter, Test&& test) const
  {
    if (this->Nodes.empty())
    {
      return false;
    }
    std::uint32_t stack[128]; // the depth stays below 48 + 32 (SegmentTree.cxx)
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

  /// Whether `nearTest(i)` holds for a segment that may meet the closed segment [a, b] (its
  /// bounding box meets the segment's, and it does not lie wholly on one side of the
  /// segment's line, with a margin far above rounding), or `boxTest(i)` for a segment whose
  /// closed bounding box meets the box [low, high], which holds [a, b]. One walk: down the
  /// boxes that meet [low, high], testing for the segment only those along it (a long line
  /// past a dense boundary, a staircase's, meets a few of them). It starts at the leaf of
  /// segment `start`, whose box holds a: the boxes above it hold a too, so they pass both
  /// tests, and only their other children are walked (16 levels of tests at 10^6
  /// segments, once per line tested). Stops at the first; safe to call from several threads
  /// at once.
  template <typename NearTest, typename BoxTest>
  bool AnyNearSegmentOrInBox(
    Point2 a, Point2 b, NearTest&& nearTest, Point2 low, Point2 high, BoxTest&& boxTest, std::size_t start) const
  {
    if (this->Nodes.empty())
    {
      return false;
    }
    const MayMeetSegment mayMeet(a, b);
    struct Entry
    {
      std::uint32_t node;
      bool near; ///< every box down to it may meet the segment
    };
    // One entry a level and one more (the depth stays below 48 + 32, SegmentTree.cxx): the
    // other children along the path, then those below the box being walked.
    Entry stack[128];
    std::size_t top = 0;
    this->BesidePath(start, [&](std::uint32_t node) { stack[top++] = { node, true }; });
    while (top > 0)
    {
      const Entry entry = stack[--top];
      const Node& node = this->Nodes[entry.node];
      if (!BoxesMeet(node.low, node.high, low, high))
      {
        continue;
      }
      const bool near = entry.near && mayMeet(node.low, node.high);
      if (node.count == 0)
      {
        stack[top++] = { node.left, near };
        stack[top++] = { node.left + 1, near };
        continue;
      }
      for (std::uint32_t k = node.first; k < node.first + node.count; ++k)
      {
        const std::uint32_t s = this->Order[k];
        const Segment2& box = this->Boxes[s];
        if ((near && mayMeet(box.a, box.b) && nearTest(static_cast<std::size_t>(s))) ||
          (BoxesMeet(box.a, box.b, low, high) && boxTest(static_cast<std::size_t>(s))))
        {
          return true;
        }
      }
    }
    return false;
  }

private:
  /// Nodes between checkpoints while the Reaches are merged (a few ms).
  static constexpr std::size_t CheckpointNodes = 1 << 15;
  /// A pseudo-angle in [0, 4) as the direction of a line, in [0, 2).
  static double HalfTurnOf(double pseudoAngle) { return pseudoAngle >= 2.0 ? pseudoAngle - 2.0 : pseudoAngle; }
  static int SectorOf(double halfTurn) { return std::min(63, static_cast<int>(halfTurn * 32.0)); }
  /// From the root down to the leaf that holds segment s: `visit` is given the other child
  /// at each level, then the leaf.
  template <typename Visit>
  void BesidePath(std::size_t s, Visit&& visit) const
  {
    const std::uint32_t place = this->PlaceOf[s];
    std::uint32_t node = 0;
    while (this->Nodes[node].count == 0)
    {
      const std::uint32_t right = this->Nodes[node].left + 1;
      const bool goRight = place >= this->Nodes[right].first;
      visit(goRight ? right - 1 : right);
      node = goRight ? right : right - 1;
    }
    visit(node);
  }
  const Reach* ReachOf(std::uint32_t node) const
  {
    return this->Reaches.empty() ? nullptr : &this->Reaches[node];
  }
  static bool BoxesMeet(Point2 lowA, Point2 highA, Point2 lowB, Point2 highB)
  {
    return highA.x >= lowB.x && lowA.x <= highB.x && highA.y >= lowB.y && lowA.y <= highB.y;
  }
  /// Whether a box may hold a point of the closed segment [a, b]: it meets the segment's
  /// box and does not lie wholly on one side of its line.
  struct MayMeetSegment
  {
    MayMeetSegment(Point2 a_, Point2 b_)
      : a(a_)
      , low{ std::min(a_.x, b_.x), std::min(a_.y, b_.y) }
      , high{ std::max(a_.x, b_.x), std::max(a_.y, b_.y) }
      , d(b_ - a_)
      , scale(std::fabs(d.x) + std::fabs(d.y))
    {
    }
    bool operator()(Point2 boxLow, Point2 boxHigh) const
    {
      if (!BoxesMeet(boxLow, boxHigh, this->low, this->high))
      {
        return false;
      }
      int below = 0;
      int above = 0;
      for (const Point2 corner : { boxLow, boxHigh, Point2{ boxLow.x, boxHigh.y }, Point2{ boxHigh.x, boxLow.y } })
      {
        const Point2 off = corner - this->a;
        const double side = Cross(this->d, off);
        const double margin = 1e-9 * this->scale * (std::fabs(off.x) + std::fabs(off.y) + this->scale);
        below += side < -margin ? 1 : 0;
        above += side > margin ? 1 : 0;
      }
      return below < 4 && above < 4;
    }
    Point2 a;
    Point2 low;
    Point2 high;
    Point2 d;
    double scale;
  };


  struct Node
  {
    Point2 low;
    Point2 high;
    std::uint32_t first = 0; ///< their segments are Order[first, ...), leaves: Order[first, first + count)
    std::uint32_t count = 0; ///< 0 for inner nodes, whose children are left and left + 1
    std::uint32_t left = 0;
  };
  void Build(std::uint32_t node, std::uint32_t first, std::uint32_t last, std::uint32_t depth,
    const Checkpoint& checkpoint);
  std::vector<Segment2> Boxes; ///< each segment's bounding box, from corner a to corner b
  std::vector<std::uint32_t> Order;
  std::vector<std::uint32_t> PlaceOf; ///< each segment's index in Order
  std::vector<Node> Nodes;
  std::vector<Reach> Reaches; ///< per node, where the tree was built with them
};

} // namespace ags

#endif
