// SPDX-License-Identifier: GPL-3.0-or-later
#include "LoopNesting.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <set>

namespace ags
{
namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

bool LexicographicallyLess(const Point2& a, const Point2& b)
{
  return a.x < b.x || (a.x == b.x && a.y < b.y);
}

CGAL::Orientation Orientation(const Point2& p, const Point2& q, const Point2& r)
{
  return CGAL::orientation(Kernel::Point_2(p.x, p.y), Kernel::Point_2(q.x, q.y), Kernel::Point_2(r.x, r.y));
}

/// The loops' vertices in one array; edge g runs from vertex g to Next(g) of its loop.
struct FlatLoops
{
  std::vector<Point2> points;
  std::vector<std::uint32_t> loopOf;
  std::vector<std::size_t> firstVertex; ///< per loop, and the total at the end

  explicit FlatLoops(const std::vector<const std::vector<Point2>*>& loops)
  {
    firstVertex.push_back(0);
    for (std::size_t l = 0; l < loops.size(); ++l)
    {
      points.insert(points.end(), loops[l]->begin(), loops[l]->end());
      loopOf.insert(loopOf.end(), loops[l]->size(), static_cast<std::uint32_t>(l));
      firstVertex.push_back(points.size());
    }
  }
  std::size_t Next(std::size_t g) const
  {
    return g + 1 == firstVertex[loopOf[g] + 1] ? firstVertex[loopOf[g]] : g + 1;
  }
  std::size_t Previous(std::size_t g) const
  {
    return g == firstVertex[loopOf[g]] ? firstVertex[loopOf[g] + 1] - 1 : g - 1;
  }
  /// The edge's lexicographically smaller and larger end.
  const Point2& Left(std::size_t edge) const
  {
    const Point2& a = points[edge];
    const Point2& b = points[Next(edge)];
    return LexicographicallyLess(a, b) ? a : b;
  }
  const Point2& Right(std::size_t edge) const
  {
    const Point2& a = points[edge];
    const Point2& b = points[Next(edge)];
    return LexicographicallyLess(a, b) ? b : a;
  }
};

/// Orders the edges that cross the sweep line from bottom to top, and a point among them.
/// Edges never cross, so the order of two edges is the same wherever both are active: it is
/// decided at the later of their left ends, which lies strictly inside the other edge's
/// span and off it.
struct BelowAtSweepLine
{
  using is_transparent = void;
  const FlatLoops* flat;

  bool operator()(std::size_t a, std::size_t b) const
  {
    if (a == b)
    {
      return false;
    }
    const Point2& aLeft = flat->Left(a);
    const Point2& bLeft = flat->Left(b);
    if (LexicographicallyLess(bLeft, aLeft))
    {
      return Orientation(bLeft, flat->Right(b), aLeft) == CGAL::RIGHT_TURN;
    }
    if (LexicographicallyLess(aLeft, bLeft))
    {
      return Orientation(aLeft, flat->Right(a), bLeft) == CGAL::LEFT_TURN;
    }
    // The two edges of one vertex: the one turning further counter-clockwise is above.
    return Orientation(aLeft, flat->Right(a), flat->Right(b)) == CGAL::LEFT_TURN;
  }
  bool operator()(std::size_t edge, const Point2& p) const
  {
    return Orientation(flat->Left(edge), flat->Right(edge), p) == CGAL::LEFT_TURN;
  }
  bool operator()(const Point2& p, std::size_t edge) const
  {
    return Orientation(flat->Left(edge), flat->Right(edge), p) == CGAL::RIGHT_TURN;
  }
};

} // namespace

LoopNesting NestLoops(
  const std::vector<const std::vector<Point2>*>& loops, const std::vector<bool>& mayEnclose)
{
  const FlatLoops flat(loops);
  const std::size_t vertexCount = flat.points.size();
  // Each loop's lexicographically first vertex, where the sweep asks what lies above it.
  std::vector<Point2> queries;
  std::vector<std::size_t> events;
  for (std::size_t l = 0; l < loops.size(); ++l)
  {
    const auto loopBegin = flat.points.begin() + static_cast<std::ptrdiff_t>(flat.firstVertex[l]);
    const auto loopEnd = flat.points.begin() + static_cast<std::ptrdiff_t>(flat.firstVertex[l + 1]);
    const auto first = std::min_element(loopBegin, loopEnd, LexicographicallyLess);
    queries.push_back(*first);
    events.push_back(static_cast<std::size_t>(first - flat.points.begin()));
  }
  std::sort(queries.begin(), queries.end(), LexicographicallyLess);
  // Only an edge the sweep line holds at some query can answer one: an edge of a loop that
  // may enclose, with a query strictly between its ends. A plate's rim so adds a few edges
  // around each hole's first vertex, not all of its own.
  std::vector<bool> answers(vertexCount, false);
  std::vector<bool> isEvent(vertexCount, false);
  for (const std::size_t g : events)
  {
    isEvent[g] = true;
  }
  for (std::size_t edge = 0; edge < vertexCount; ++edge)
  {
    if (!mayEnclose[flat.loopOf[edge]])
    {
      continue;
    }
    const auto next =
      std::upper_bound(queries.begin(), queries.end(), flat.Left(edge), LexicographicallyLess);
    if (next != queries.end() && LexicographicallyLess(*next, flat.Right(edge)))
    {
      answers[edge] = true;
      for (const std::size_t end : { edge, flat.Next(edge) })
      {
        if (!isEvent[end])
        {
          isEvent[end] = true;
          events.push_back(end);
        }
      }
    }
  }
  std::sort(events.begin(), events.end(), [&](std::size_t a, std::size_t b) {
    return LexicographicallyLess(flat.points[a], flat.points[b]);
  });

  LoopNesting nesting{ std::vector<std::size_t>(loops.size(), NoEnclosingLoop),
    std::vector<std::size_t>(loops.size(), 0) };
  std::vector<bool> swept(loops.size(), false);
  // Whether the loop's interior lies below each edge where it crosses the sweep line.
  std::vector<bool> interiorBelow(vertexCount, false);
  std::vector<bool> counterClockwise(loops.size(), false);
  using Status = std::set<std::size_t, BelowAtSweepLine>;
  Status status(BelowAtSweepLine{ &flat });
  std::vector<Status::iterator> place(vertexCount, status.end());
  for (const std::size_t g : events)
  {
    const Point2& p = flat.points[g];
    const std::size_t loop = flat.loopOf[g];
    const std::size_t incident[2] = { flat.Previous(g), g };
    // An edge that ends here gives its place to one that starts here: the hint keeps that
    // insertion constant-time.
    Status::iterator hint = status.end();
    for (const std::size_t edge : incident)
    {
      if (place[edge] != status.end())
      {
        hint = status.erase(place[edge]);
      }
    }
    if (!swept[loop])
    {
      // The loop's lexicographically first vertex is convex: its turn is the loop's
      // orientation. The nearest edge above it tells the loop's surroundings.
      swept[loop] = true;
      counterClockwise[loop] =
        Orientation(flat.points[flat.Previous(g)], p, flat.points[flat.Next(g)]) == CGAL::LEFT_TURN;
      hint = status.lower_bound(p);
      if (hint != status.end())
      {
        const std::size_t above = flat.loopOf[*hint];
        nesting.enclosing[loop] = interiorBelow[*hint] ? above : nesting.enclosing[above];
        nesting.depth[loop] = interiorBelow[*hint] ? nesting.depth[above] + 1 : nesting.depth[above];
      }
    }
    for (const std::size_t edge : incident)
    {
      if (answers[edge] && &flat.Left(edge) == &p)
      {
        // Counter-clockwise, the interior lies left of an edge's direction: below it
        // where the edge runs right to left.
        const bool runsLeft = edge != g;
        interiorBelow[edge] = counterClockwise[loop] == runsLeft;
        place[edge] = status.insert(hint, edge);
      }
    }
  }
  return nesting;
}

} // namespace ags
