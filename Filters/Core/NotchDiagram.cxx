// SPDX-License-Identifier: GPL-3.0-or-later
#include "NotchDiagram.h"

#include "DentDiagram.h"
#include "DiagramBuilder.h"
#include "InputError.h"
#include "LoopBridging.h"
#include "RectangleDiagram.h"
#include "Release.h"
#include "Threads.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <tuple>

namespace ags
{
namespace diagram
{
namespace
{

// Items per thread at least: the search from a reflex vertex takes a few µs, its pair search
// far less.
constexpr std::size_t SearchesPerThread = 256;
constexpr std::size_t PairSearchesPerThread = 1024;

} // namespace

/// The notch diagram (paper 4.2, 5.3, 5.4): each reflex vertex's best line by eqn (5), lines
/// that resolve two reflex vertices where they are cheaper (eqn 6), and bridges to the holes
/// that no line reaches.
NotchDiagram BuildNotch(DiagramBuilder& builder)
{
  NotchDiagram diagram;
  diagram.reflexCount = builder.Reflex.size();
  // The lines in a function of their own: its search structures (the best line of each
  // reflex vertex, their tree, the pairs) are freed when it returns, before the bridges and
  // the part count need memory of their own (at 10^6 vertices they set stage 2's peak).
  const auto findLines = [&builder, &diagram] {
    const double lc = builder.Edges.CharacteristicLength;
    const double lengthWeight = std::max(builder.Options.lengthWeight, 1e-12);

    // Each reflex vertex's best single split line, by eqn (5); ties go to the candidate
    // first in loop order.
    struct Best
    {
      FarEnd end{ 0, 0.0 };
      double factor = HUGE_VAL;
      double length = 0.0;
      SplitLineFallback fallback = SplitLineFallback::None;
    };
    std::vector<Segment2> reflexPoints;
    reflexPoints.reserve(builder.Reflex.size());
    for (std::size_t g : builder.Reflex)
    {
      reflexPoints.push_back({ builder.Edges.Position(g), builder.Edges.Position(g) });
    }
    // Abort checks inside its build (at 10^6 vertices, 0.1-0.2 s), at the fraction the set-up
    // ended with.
    SegmentTree reflexTree(reflexPoints, [&builder](double) { ReportProgress(builder.Progress, 0.1); });
    // The reflex vertices whose points lie in a box (any order: the callers sort or take
    // the least).
    const auto visitReflex = [&reflexTree](Point2 low, Point2 high, auto&& visit) {
      reflexTree.AnyInBox(low, high, [&visit](std::size_t q) {
        visit(q);
        return false;
      });
    };
    std::vector<Best> best(builder.Reflex.size());
    std::vector<std::vector<Ranked>> allCandidates(builder.Options.keepCandidates ? builder.Reflex.size() : 0);
    std::vector<bool> resolved(builder.Reflex.size(), false);
    // The search from each reflex vertex only reads the builder and writes its own entries:
    // blocks of reflex vertices go to whichever thread is free, each with a cursor of its
    // own (in equal halves, one thread waited 0.15 s for the other at 10^6 vertices).
    const std::size_t searchThreads =
      ThreadCount(builder.Options.threads, builder.Reflex.size(), SearchesPerThread);
    ChunkProgress searchProgress(builder.Progress, 0.1, 0.7, ReflexPerReport);
    const auto searchReport = [&](std::size_t thread, std::size_t done) {
      searchProgress.Step(thread, done, builder.Reflex.size());
    };
    ForEachBlock(builder.Reflex.size(), searchThreads, ReflexPerReport,
      [&](std::size_t, std::size_t first, std::size_t last) {
      SegmentTree::Cursor cursor(builder.Tree);
      std::vector<Ranked> candidates; // buffers reused for every vertex of the block
      std::vector<FarEnd> ends;
      std::vector<Ranked> ordered;
      std::vector<DiagramBuilder::Found> found;
      for (std::size_t r = first; r < last; ++r)
      {
        const std::size_t g = builder.Reflex[r];
        const double angleFloor = builder.Options.angleWeight * builder.MinimumAngleTerm(g);
        const Point2 v = builder.Edges.Position(g);
        candidates.clear();
        if (!builder.Options.keepCandidates)
        {
          if (const auto nearest = builder.NearestCandidate(g, angleFloor, cursor, found, ordered))
          {
            candidates.push_back(*nearest);
          }
        }
        else
        {
          // Every admissible candidate within the final radius is kept: whole boxes, searched
          // again at each radius.
          // Grow the search until no farther candidate could have a smaller W (the angle term's
          // minimum at g plus the length term bounds W from below).
          for (double radius = builder.Options.elementSize; radius < 4.0 * lc + builder.Options.elementSize;
               radius *= 2.0)
          {
            candidates.clear();
            builder.Candidates(g, radius, builder.MinEndDistance, ends);
            // Other reflex vertices in reach are candidates too: a line that ends at one may be
            // all that is admissible when the edges around are constrained.
            const auto sector = builder.SectorBox(g, radius);
            visitReflex(sector.first, sector.second, [&](std::size_t q) {
              if (q != r && WithinReach(Length(reflexPoints[q].a - v), radius))
              {
                ends.push_back({ builder.Reflex[q], 0.0 });
              }
            });
            std::sort(ends.begin(), ends.end());
            ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
            // W needs no visibility test: rank the resolving candidates by it, then test
            // visibility in that order, stopping at the first visible one.
            ordered.clear();
            for (const FarEnd& end : ends)
            {
              const Point2 stop = builder.Edges.PositionAt(end.segment, end.t);
              if (builder.Resolves(g, stop - v))
              {
                ordered.emplace_back(end, builder.Factor(g, end));
              }
            }
            std::sort(ordered.begin(), ordered.end());
            double bestFactor = HUGE_VAL;
            for (const Ranked& entry : ordered)
            {
              if (builder.Visible(g, entry.end))
              {
                candidates.push_back(entry);
                bestFactor = std::min(bestFactor, entry.factor);
                if (!builder.Options.keepCandidates)
                {
                  break;
                }
              }
            }
            if (candidates.empty())
            {
              continue;
            }
            // No farther line can beat the best within `reach`; lines more than four times as
            // long as the best one are not sought (they could win only by their angles, and
            // seeking them would make the search cover the face).
            const auto winner = std::min_element(candidates.begin(), candidates.end());
            const double bestLength = Length(builder.Edges.PositionAt(winner->end.segment, winner->end.t) - v);
            const double reach = (bestFactor - angleFloor) * lc / lengthWeight;
            if (radius >= std::min(reach, 4.0 * bestLength) || radius >= 2.0 * lc)
            {
              break;
            }
          }
        }
        SplitLineFallback fallback = SplitLineFallback::None;
        if (candidates.empty() && builder.MinEndDistance > 0.0)
        {
          // The next best choice, as a last resort: no distance from edge ends.
          fallback = SplitLineFallback::NoEndDistance;
          builder.Candidates(g, 4.0 * lc + builder.Options.elementSize, 0.0, ends);
          for (const FarEnd& end : ends)
          {
            if (const auto factor = builder.Evaluate(g, end, HUGE_VAL))
            {
              candidates.emplace_back(end, *factor);
            }
          }
        }
        if (candidates.empty())
        {
          // Where no projection, node or vertex falls in a narrow resolving sector (a sharp
          // reflex vertex of a general polygon): the line along the sector's middle to the
          // boundary it meets first, which always resolves the vertex.
          fallback = SplitLineFallback::SectorMiddle;
          const double phi = builder.Edges.AngleAt(g);
          const double middle = 0.5 * (std::max(0.0, phi - builder.MaxResolvedAngle) +
            std::min(phi, builder.MaxResolvedAngle)) * Pi / 180.0;
          const Point2 next = Unit(builder.Edges.EdgesAt(g).second);
          const Point2 direction = Rotated(next, middle);
          const auto hit = builder.Extend(g, direction);
          if (hit && !(hit->end.t > 0.0 && builder.Edges.EdgeFrozenAt(hit->end.segment)))
          {
            if (const auto factor = builder.Evaluate(g, hit->end, HUGE_VAL))
            {
              candidates.emplace_back(hit->end, *factor);
            }
          }
        }
        if (candidates.empty())
        {
          const Point2 p = builder.Edges.Position(g);
          std::ostringstream s;
          s << "reflex vertex " << builder.Edges.LocalIndex(g) << " of loop "
            << builder.Edges.LoopOf(g) << " at " << builder.PlaceName(p)
            << " has no admissible split line (every line that would "
               "resolve it leaves the face, crosses the boundary or ends on a constrained edge)";
          throw InputError(s.str());
        }
        // Boundary nodes an element size or two beside a winning projection (paper 5.4: the
        // boundary rediscretized at ElementSize) may make a better line.
        const auto projected = std::min_element(candidates.begin(), candidates.end());
        const FarEnd projection = projected->end;
        const double bound = builder.Options.keepCandidates ? HUGE_VAL : projected->factor;
        // Only a line whose W may come below `bound` is evaluated: the angle floor plus the
        // length term bound W from below (with a margin, so that rounding decides nothing).
        auto mayBeat = [&](Point2 stop) {
          return !(angleFloor + builder.Options.lengthWeight * Length(stop - v) / lc >=
            bound + 1e-9 * (1.0 + std::fabs(bound)));
        };
        if (projection.t > 0.0 || !IsVertexKind(builder.Edges.Node(projection.segment).kind))
        {
          // A reflex vertex within an element size of the projection (Fig. 7a) may take the
          // line instead, so that no sliver remains between the two.
          const Point2 foot = builder.Edges.PositionAt(projection.segment, projection.t);
          const double near = builder.Options.elementSize;
          visitReflex({ foot.x - near, foot.y - near }, { foot.x + near, foot.y + near },
            [&](std::size_t q) {
              const FarEnd other{ builder.Reflex[q], 0.0 };
              if (q != r && WithinReach(Length(reflexPoints[q].a - foot), near) &&
                mayBeat(reflexPoints[q].a))
              {
                if (const auto factor = builder.Evaluate(g, other, bound))
                {
                  candidates.emplace_back(other, *factor);
                }
              }
            });
          const double along = builder.Edges.AlongEdge(projection.segment, projection.t);
          for (double offset : { -2.0, -1.0, 1.0, 2.0 })
          {
            const auto located =
              builder.Edges.Locate(projection.segment, along + offset * builder.Options.elementSize);
            const FarEnd beside{ located.first, located.second };
            if (located.first != FaceBoundary::NoSegment &&
              builder.PairVertexAllowed(located.first, located.second, builder.MinEndDistance) &&
              mayBeat(builder.Edges.PositionAt(located.first, located.second)))
            {
              if (const auto factor = builder.Evaluate(g, beside, bound))
              {
                candidates.emplace_back(beside, *factor);
              }
            }
          }
        }
        const auto winner = std::min_element(candidates.begin(), candidates.end());
        best[r] = { winner->end, winner->factor,
          Length(builder.Edges.PositionAt(winner->end.segment, winner->end.t) - builder.Edges.Position(g)),
          fallback };
        if (builder.Options.keepCandidates)
        {
          allCandidates[r] = candidates;
        }
      }
    }, searchReport);

    // Lines between two reflex vertices that resolve both (eqn 6), where one line is cheaper
    // than the two it replaces; matched greedily by the W they save.
    struct Pair
    {
      std::size_t a;
      std::size_t b;
      double factor;
      double saving;
    };
    // A line replacing two must be shorter than about the two together: search twice a
    // vertex's own line, and let the partner with the longer line find the pair.
    auto pairRadius = [&](std::size_t r) {
      return std::max(2.0 * best[r].length, 0.5 * builder.Options.elementSize);
    };
    // The paper's pairs (Fig. 7, eqn 6) are reflex vertices whose two lines would leave a
    // sliver between them: one lies within an element size of the other's own line or of
    // the extension of one of its edges (the orthogonal directions of a rectilinear face).
    // A pair farther off would trade two orthogonal lines for one slanted across the face:
    // on a rectilinear face, no rectangles.
    auto nearOwnLines = [&](std::size_t r, Point2 other) {
      const std::size_t g = builder.Reflex[r];
      const Point2 v = builder.Edges.Position(g);
      const Point2 offset = other - v;
      const Point2 ownLine = builder.Edges.PositionAt(best[r].end.segment, best[r].end.t) - v;
      const double ownLength = Length(ownLine);
      const double near = builder.Options.elementSize;
      return (ownLength > 0.0 && std::fabs(Cross(ownLine, offset)) <= near * ownLength) ||
        std::fabs(Cross(builder.UnitEdges[g].first, offset)) <= near ||
        std::fabs(Cross(builder.UnitEdges[g].second, offset)) <= near;
    };
    // Found per block, then joined in reflex order: the same list as one thread finds.
    const std::size_t threads =
      ThreadCount(builder.Options.threads, builder.Reflex.size(), PairSearchesPerThread);
    std::vector<std::vector<Pair>> pairsFound(
      (builder.Reflex.size() + ReflexPerReport - 1) / ReflexPerReport);
    ChunkProgress pairProgress(builder.Progress, 0.7, 0.9, ReflexPerReport);
    const auto pairReport = [&](std::size_t thread, std::size_t done) {
      pairProgress.Step(thread, done, builder.Reflex.size());
    };
    ForEachBlock(builder.Reflex.size(), threads, ReflexPerReport,
      [&](std::size_t, std::size_t first, std::size_t last) {
      std::vector<Pair> found;
      for (std::size_t r = first; r < last; ++r)
      {
        const std::size_t g = builder.Reflex[r];
        const Point2 v = builder.Edges.Position(g);
        const double radius = pairRadius(r);
        const auto sector = builder.SectorBox(g, radius);
        // The reflex vertices in the sector's box, met through the tree in the resolving
        // directions only, depth first: the order does not matter (each pair is met from
        // one side only, and the pairs are sorted below), and a nearest-first walk paid for
        // its heap (a fifth of the notch diagram's instructions on skylines).
        const DiagramBuilder::ResolvingSector resolving = builder.SectorOf(g);
        const auto enter = [&](Point2 low, Point2 high) {
          return BoxesMeet({ low, high }, sector.first, sector.second) && resolving.MayResolve(low, high);
        };
        reflexTree.Any(enter, [&](std::size_t q) {
          // Within the radius, not just within the sector's box: the box reaches farther in
          // some directions than in others, and the pairs found would turn with the face.
          const double distance = Length(reflexPoints[q].a - v);
          if (!WithinReach(distance, radius) || (q <= r && WithinReach(distance, pairRadius(q))))
          {
            return false; // out of reach, or evaluated from q's side
          }
          const std::size_t h = builder.Reflex[q];
          const Point2 w = builder.Edges.Position(h);
          const FarEnd end{ h, 0.0 };
          if (q == r || !builder.Resolves(g, w - v) || !builder.Resolves(h, v - w) ||
            !(nearOwnLines(r, w) || nearOwnLines(q, v)))
          {
            return false;
          }
          const double factor = builder.Factor(g, end);
          // Where one line only ties with two, two lines it is: the tie must not depend on
          // rounding, so the saving must be clear.
          const double saving = best[r].factor + best[q].factor - factor;
          if (saving > 1e-9 * (best[r].factor + best[q].factor) && builder.Visible(g, end))
          {
            found.push_back({ std::min(r, q), std::max(r, q), factor, saving });
          }
          return false;
        });
      }
      pairsFound[first / ReflexPerReport] = std::move(found);
    }, pairReport);
    std::vector<Pair> pairs;
    for (const std::vector<Pair>& found : pairsFound)
    {
      pairs.insert(pairs.end(), found.begin(), found.end());
    }
    // The searches are done: their memory goes before the lines are written.
    Release(pairsFound);
    reflexTree = SegmentTree(std::vector<Segment2>());
    Release(reflexPoints);
    builder.FreeSearch();
    std::sort(pairs.begin(), pairs.end(), [](const Pair& x, const Pair& y) {
      return std::make_tuple(-Quantized(x.saving), x.a, x.b) <
        std::make_tuple(-Quantized(y.saving), y.a, y.b);
    });
    pairs.erase(std::unique(pairs.begin(), pairs.end(),
                  [](const Pair& x, const Pair& y) { return x.a == y.a && x.b == y.b; }),
      pairs.end());
    diagram.splitLines.reserve(builder.Reflex.size());
    for (const Pair& pair : pairs)
    {
      if (resolved[pair.a] || resolved[pair.b])
      {
        if (builder.Options.keepCandidates)
        {
          diagram.candidates.push_back(
            builder.MakeLine(builder.Reflex[pair.a], { builder.Reflex[pair.b], 0.0 }, pair.factor, true));
        }
        continue;
      }
      resolved[pair.a] = resolved[pair.b] = true;
      diagram.splitLines.push_back(
        builder.MakeLine(builder.Reflex[pair.a], { builder.Reflex[pair.b], 0.0 }, pair.factor, true));
    }
    for (std::size_t r = 0; r < builder.Reflex.size(); ++r)
    {
      if (!resolved[r])
      {
        diagram.splitLines.push_back(builder.MakeLine(builder.Reflex[r], best[r].end, best[r].factor, false));
        diagram.splitLines.back().fallback = best[r].fallback;
      }
      if (builder.Options.keepCandidates)
      {
        for (const auto& candidate : allCandidates[r])
        {
          if (resolved[r] || !(candidate.end == best[r].end))
          {
            diagram.candidates.push_back(
              builder.MakeLine(builder.Reflex[r], candidate.end, candidate.factor, false));
          }
        }
      }
    }
  };
  findLines();
  // Multiloop faces (paper 5.5): a split line between two loops joins them; holes that no
  // split line reaches get bridges of their own, which cross no split line.
  ReportProgress(builder.Progress, 0.9);
  builder.MergeCloseEnds(diagram.splitLines);
  diagram.bridges = JoinLoops(builder.Edges, builder.Options, diagram.splitLines);
  ReportProgress(builder.Progress, 0.95);
  builder.CountParts(diagram);
  return diagram;
}

} // namespace diagram

double SplitLineFactor(Point2 start, Point2 end, const std::pair<Point2, Point2>& startEdges,
  const std::pair<Point2, Point2>& endEdges, double angleWeight, double lengthWeight,
  double characteristicLength)
{
  using diagram::Unit;
  return diagram::FactorOfUnitEdges(end - start,
    { Unit(startEdges.first), Unit(startEdges.second), Unit(endEdges.first), Unit(endEdges.second) },
    angleWeight, lengthWeight, characteristicLength);
}

NotchDiagram BuildNotchDiagram(MarkedFace face, const NotchDiagramOptions& options,
  const std::vector<bool>& frozenLoops, const std::vector<FrozenEdge>& frozenEdges,
  const ProgressCallback& progress)
{
  if (!(options.elementSize > 0.0) || !std::isfinite(options.elementSize))
  {
    throw InputError("ElementSize must be a positive number");
  }
  // NaN passes VTK's clamped set macros: every range is checked here.
  auto refuse = [](const char* name, double value, const char* range) {
    std::ostringstream s;
    s << name << " must lie in " << range << ", got " << value;
    throw InputError(s.str());
  };
  if (!(options.splitAngleTolerance >= 0.0 && options.splitAngleTolerance < 90.0))
  {
    refuse("SplitAngleTolerance", options.splitAngleTolerance, "[0, 90) degrees");
  }
  if (!(options.angleWeight >= 0.0 && std::isfinite(options.angleWeight)))
  {
    refuse("AngleWeight", options.angleWeight, "[0, inf)");
  }
  if (!(options.lengthWeight >= 0.0 && std::isfinite(options.lengthWeight)))
  {
    refuse("LengthWeight", options.lengthWeight, "[0, inf)");
  }
  if (std::isnan(options.minEdgeEndDistance))
  {
    refuse("MinEdgeEndDistance", options.minEdgeEndDistance, "[0, inf), or < 0 for ElementSize");
  }
  SplitSmoothHoles(face, options.smoothHoleSplits);
  ReportProgress(progress, 0.02);
  diagram::DiagramBuilder builder(face, options, frozenLoops, frozenEdges, progress);
  ReportProgress(progress, 0.1);
  NotchDiagram diagram = options.type == DiagramType::Dent ? diagram::BuildDent(builder)
    : options.type == DiagramType::MinimumRectangles      ? diagram::BuildMinimumRectangles(builder)
                                                          : diagram::BuildNotch(builder);
  diagram.face = std::move(face); // the builder, which refers to it, is done
  ReportProgress(progress, 1.0);
  return diagram;
}

} // namespace ags
