// SPDX-License-Identifier: GPL-3.0-or-later
#include "StoppedLines.h"

#include "Threads.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <tuple>
#include <utility>

namespace ags
{
namespace
{

// MeetingPairs' segments per block of work, and at least per thread.
constexpr std::size_t PairBlock = 256;
constexpr std::size_t SegmentsPerThread = 4096;

/// The cells of a uniform grid over a set of lines, about one per line, and the walk of a
/// line through them.
class GridCells
{
public:
  /// Cells over the box of `lines` (for stopped lines, the full ones: their stopped parts
  /// lie inside it), about one per line.
  explicit GridCells(const std::vector<Segment2>& lines)
  {
    const std::size_t n = std::max<std::size_t>(lines.size(), 1);
    Point2 high{ -HUGE_VAL, -HUGE_VAL };
    this->Low = { HUGE_VAL, HUGE_VAL };
    for (const Segment2& s : lines)
    {
      this->Low = { std::min({ this->Low.x, s.a.x, s.b.x }), std::min({ this->Low.y, s.a.y, s.b.y }) };
      high = { std::max({ high.x, s.a.x, s.b.x }), std::max({ high.y, s.a.y, s.b.y }) };
    }
    if (lines.empty())
    {
      this->Low = high = { 0.0, 0.0 };
    }
    const double width = high.x - this->Low.x;
    const double height = high.y - this->Low.y;
    const double extent = std::max({ width, height, 1e-300 });
    // At most 4n cells along each axis (a thin box).
    const double cap = 4.0 * static_cast<double>(n);
    this->CellSize = std::max({ std::sqrt(width * height / static_cast<double>(n)), 1e-12 * extent,
      width / cap, height / cap });
    this->PerCell = 1.0 / this->CellSize;
    this->NX = static_cast<std::size_t>(width / this->CellSize) + 1;
    this->NY = static_cast<std::size_t>(height / this->CellSize) + 1;
    // Far above the rounding of a point on a line or of a cell's border, far below a cell.
    this->Margin = 1e-9 *
      std::max({ extent, std::fabs(this->Low.x), std::fabs(this->Low.y), std::fabs(high.x), std::fabs(high.y) });
  }

  std::size_t Count() const { return this->NX * this->NY; }

  /// Far above the rounding of a point on a line, far below a cell: lines that meet lie
  /// within it of each other, and those that come no closer are no concern of the callers.
  double NearDistance() const { return 1e3 * this->Margin; }

  /// Calls visitCell(cell, enter) for each cell that s, widened by the margin, passes through, in
  /// the order of the fraction of s at which it enters them (each cell's widened by the
  /// margin), until that passes bound(): column by column, and in each column row by row.
  /// A point of s lies in one of the cells of the walk of every segment through it, though
  /// the walks round differently.
  template <typename Bound, typename VisitCell>
  void Walk(const Segment2& s, Bound&& bound, VisitCell&& visitCell) const
  {
    const Point2 d = s.b - s.a;
    const double stepX = d.x < 0.0 ? -1.0 : 1.0;
    const double stepY = d.y < 0.0 ? -1.0 : 1.0;
    const double perX = d.x != 0.0 ? 1.0 / d.x : 0.0;
    const double perY = d.y != 0.0 ? 1.0 / d.y : 0.0;
    // The fraction of s at which it reaches the border of cell `cell` that it crosses first
    // (entering, widened back by the margin) or last along an axis (from `start`, changing
    // by 1 / `per` along s); `atRest` if the coordinate does not change.
    auto fractionAt = [this](long long cell, double step, bool entering, double low, double start, double per,
                        double atRest) {
      if (per == 0.0)
      {
        return atRest;
      }
      const bool upper = (step > 0.0) != entering;
      const double border = low + this->CellSize * static_cast<double>(cell + (upper ? 1 : 0)) +
        (entering ? -step : step) * this->Margin;
      return std::clamp((border - start) * per, 0.0, 1.0);
    };
    const long long lastColumn = this->Column(s.b.x + stepX * this->Margin);
    for (long long x = this->Column(s.a.x - stepX * this->Margin);; x += static_cast<long long>(stepX))
    {
      const double enter = fractionAt(x, stepX, true, this->Low.x, s.a.x, perX, 0.0);
      if (enter > bound())
      {
        return;
      }
      const double leave = fractionAt(x, stepX, false, this->Low.x, s.a.x, perX, 1.0);
      const long long lastRow = this->Row(s.a.y + leave * d.y + stepY * this->Margin);
      for (long long y = this->Row(s.a.y + enter * d.y - stepY * this->Margin);; y += static_cast<long long>(stepY))
      {
        const double enterCell = std::max(enter, fractionAt(y, stepY, true, this->Low.y, s.a.y, perY, 0.0));
        if (enterCell > bound())
        {
          break;
        }
        visitCell(static_cast<std::size_t>(y) * this->NX + static_cast<std::size_t>(x), enterCell);
        if (y == lastRow)
        {
          break;
        }
      }
      if (x == lastColumn)
      {
        return;
      }
    }
  }

  /// The walk of the whole of s.
  template <typename VisitCell>
  void Walk(const Segment2& s, VisitCell&& visitCell) const
  {
    this->Walk(s, [] { return HUGE_VAL; }, visitCell);
  }

private:
  long long Column(double x) const
  {
    return static_cast<long long>(
      std::clamp(std::floor((x - this->Low.x) * this->PerCell), 0.0, static_cast<double>(this->NX - 1)));
  }
  long long Row(double y) const
  {
    return static_cast<long long>(
      std::clamp(std::floor((y - this->Low.y) * this->PerCell), 0.0, static_cast<double>(this->NY - 1)));
  }

  Point2 Low;
  double CellSize = 1.0;
  double PerCell = 1.0; ///< 1 / CellSize
  double Margin = 0.0;
  std::size_t NX = 1;
  std::size_t NY = 1;
};

/// A uniform grid of lines, filled one at a time, each listed in every cell it passes
/// through, and walked along a line. For lines that seldom cross (stopped lines do not),
/// those listed in the cells along a line are lines near it, not every line whose box
/// meets its box (on a star, whose extensions all cross its core, most lines).
class LineGrid
{
public:
  explicit LineGrid(const std::vector<Segment2>& lines)
    : Cells(lines)
    , Head(this->Cells.Count(), NoEntry)
  {
  }

  /// Room for `entries` cell entries of lines, before lines are listed.
  void Reserve(std::size_t entries) { this->Entries.reserve(entries); }

  /// Calls visit(line) for each line listed in the cells along s that s enters no later
  /// than bound() (a fraction of s, asked again at each cell), in their order along s; a
  /// line that passes through several of them is visited once for each. Keeps the cells
  /// for ListInWalkedCells.
  template <typename Bound, typename Visit>
  void VisitAlong(const Segment2& s, Bound&& bound, Visit&& visit)
  {
    this->Walked.clear();
    this->Cells.Walk(s, bound, [&](std::size_t cell, double enter) {
      this->Walked.push_back({ cell, enter });
      for (std::uint32_t e = this->Head[cell]; e != NoEntry; e = this->Entries[e].next)
      {
        visit(static_cast<std::size_t>(this->Entries[e].line));
      }
    });
  }

  /// Lists `line`, later than every line listed so far, in every cell that s passes through.
  void ListAlong(std::size_t line, const Segment2& s)
  {
    this->Cells.Walk(s, [&](std::size_t cell, double) { this->List(line, cell); });
  }

  /// Calls visit(line) for each line listed in the cells along s that is later than
  /// `after`, where every line was listed by ListAlong in increasing order (a cell's lines
  /// come latest first); once for each such cell. Reads only: threads may call it at once.
  template <typename Visit>
  void VisitListedAfter(const Segment2& s, std::size_t after, Visit&& visit) const
  {
    this->Cells.Walk(s, [&](std::size_t cell, double) {
      for (std::uint32_t e = this->Head[cell]; e != NoEntry && this->Entries[e].line > after; e = this->Entries[e].next)
      {
        visit(static_cast<std::size_t>(this->Entries[e].line));
      }
    });
  }

  /// Lists `line` in the cells of the last walk that the walk entered no later than `upTo`
  /// (a fraction of the walked segment): the cells the segment's part up to there passes
  /// through, without a walk of their own.
  void ListInWalkedCells(std::size_t line, double upTo)
  {
    for (const WalkedCell& walked : this->Walked)
    {
      if (walked.enter <= upTo)
      {
        this->List(line, walked.cell);
      }
    }
  }

  /// Far above the rounding of a point on a line, far below a cell (GridCells).
  double NearDistance() const { return this->Cells.NearDistance(); }

private:
  static constexpr std::uint32_t NoEntry = ~std::uint32_t{ 0 };
  /// A line listed in a cell, and the cell's entry listed before it.
  struct Entry
  {
    std::uint32_t line;
    std::uint32_t next;
  };
  /// A cell of the last walk, and the fraction of its segment at which the walk entered it.
  struct WalkedCell
  {
    std::size_t cell;
    double enter;
  };

  void List(std::size_t line, std::size_t cell)
  {
    this->Entries.push_back({ static_cast<std::uint32_t>(line), this->Head[cell] });
    this->Head[cell] = static_cast<std::uint32_t>(this->Entries.size() - 1);
  }

  GridCells Cells;
  std::vector<std::uint32_t> Head; ///< each cell's last entry, else NoEntry
  std::vector<Entry> Entries;
  std::vector<WalkedCell> Walked;
};

/// The distance from p to segment s.
double DistanceToSegment(Point2 p, const Segment2& s)
{
  const Point2 d = s.b - s.a;
  const double squared = Dot(d, d);
  const double t = squared > 0.0 ? std::clamp(Dot(p - s.a, d) / squared, 0.0, 1.0) : 0.0;
  return Length(p - (s.a + t * d));
}

/// Whether two segments cross (by rounded orientations) or come within `distance`: where
/// rounding gets an orientation wrong, an end lies within rounding of the other segment.
bool Near(const Segment2& s, const Segment2& t, double distance)
{
  const Point2 d = s.b - s.a;
  const Point2 e = t.b - t.a;
  const double tFromS[2] = { Cross(d, t.a - s.a), Cross(d, t.b - s.a) };
  const double sFromT[2] = { Cross(e, s.a - t.a), Cross(e, s.b - t.a) };
  const bool tAcrossS = (tFromS[0] < 0.0) != (tFromS[1] < 0.0);
  const bool sAcrossT = (sFromT[0] < 0.0) != (sFromT[1] < 0.0);
  if (tAcrossS && sAcrossT)
  {
    return true;
  }
  // A segment wholly on one side of the other's line, more than twice the distance from
  // it, comes no nearer (the factor far above rounding): most pairs of a star's
  // neighbouring lines, without the four distances' square roots.
  const auto apart = [distance](const double (&cross)[2], Point2 direction, bool across) {
    const double least = std::min(std::fabs(cross[0]), std::fabs(cross[1]));
    return !across && least * least > 4.0 * distance * distance * Dot(direction, direction);
  };
  if (apart(tFromS, d, tAcrossS) || apart(sFromT, e, sAcrossT))
  {
    return false;
  }
  return std::min({ DistanceToSegment(s.a, t), DistanceToSegment(s.b, t), DistanceToSegment(t.a, s),
           DistanceToSegment(t.b, s) }) <= distance;
}

/// A crossing of a line with an earlier one, at `along` (a fraction of the line).
struct Crossing
{
  double along;
  std::size_t line;
};

} // namespace

std::vector<LineStop> StopAtEarlierLines(const std::vector<Segment2>& lines,
  const std::vector<std::size_t>& origins, double tolerance,
  std::vector<std::pair<std::size_t, std::size_t>>* meetingPairs)
{
  std::vector<LineStop> stops(lines.size());
  std::vector<Segment2> stopped; // the lines so far, as stopped
  stopped.reserve(lines.size());
  LineGrid grid(lines);
  grid.Reserve(2 * lines.size());
  std::vector<std::size_t> seen(lines.size(), 0); // the walk that last tested each line
  std::size_t walk = 0;
  // The grid of the full lines whose visit order the rule keeps among crossings within the
  // tolerance of each other; built at the first such tie.
  std::optional<SegmentGrid> fullLines;
  std::vector<Crossing> crossings;
  std::vector<std::size_t> walked; // the earlier lines the last walk met, for meetingPairs
  for (std::size_t i = 0; i < lines.size(); ++i)
  {
    const Segment2& line = lines[i];
    const Point2 d = line.b - line.a;
    const double alongTolerance = tolerance / Length(d); // as a fraction of the line
    const Segment2 box = BoxOf(line);
    // The crossings that decide the stop: the nearest, and those that chain from it, each
    // within twice the tolerance of the last (the visit order decides among them; any
    // other lies more than the tolerance past them all, and loses to each). The walk
    // looks that far past the nearest so far; a longer chain walks again, farther.
    double reach = 8.0 * alongTolerance;
    std::size_t chain = 0;
    for (;;)
    {
      ++walk;
      crossings.clear();
      walked.clear();
      double nearest = HUGE_VAL;
      grid.VisitAlong(
        line, [&] { return nearest + reach; },
        [&](std::size_t j) {
          if (seen[j] == walk)
          {
            return;
          }
          seen[j] = walk;
          if (meetingPairs)
          {
            walked.push_back(j);
          }
          if (origins[j] == origins[i] || !BoxesMeet(BoxOf(stopped[j]), box.a, box.b) ||
            !SegmentsCross(line, stopped[j]))
          {
            return;
          }
          const Point2 e = stopped[j].b - stopped[j].a;
          const double acrossTolerance = tolerance / Length(e);
          const double denominator = Cross(d, e);
          const double along = Cross(stopped[j].a - line.a, e) / denominator;
          const double across = Cross(stopped[j].a - line.a, d) / denominator;
          if (along > alongTolerance && along < 1.0 - alongTolerance && across > acrossTolerance &&
            across < 1.0 - acrossTolerance)
          {
            crossings.push_back({ along, j });
            nearest = std::min(nearest, along);
          }
        });
      crossings.erase(std::remove_if(crossings.begin(), crossings.end(),
                        [&](const Crossing& c) { return c.along > nearest + reach; }),
        crossings.end());
      std::sort(crossings.begin(), crossings.end(),
        [](const Crossing& a, const Crossing& b) { return std::tie(a.along, a.line) < std::tie(b.along, b.line); });
      chain = crossings.empty() ? 0 : 1;
      while (chain < crossings.size() && crossings[chain].along - crossings[chain - 1].along <= 2.0 * alongTolerance)
      {
        ++chain;
      }
      if (chain == 0 || crossings[chain - 1].along + 4.0 * alongTolerance <= nearest + reach)
      {
        break;
      }
      reach = crossings[chain - 1].along - nearest + 8.0 * alongTolerance;
    }
    LineStop& stop = stops[i];
    if (chain == 1)
    {
      stop = { crossings.front().along, crossings.front().line };
    }
    else if (chain > 1)
    {
      if (!fullLines)
      {
        fullLines.emplace(lines);
      }
      std::sort(crossings.begin(), crossings.begin() + static_cast<std::ptrdiff_t>(chain),
        [&](const Crossing& a, const Crossing& b) {
          return fullLines->VisitRank(a.line, box.a) < fullLines->VisitRank(b.line, box.a);
        });
      for (std::size_t k = 0; k < chain; ++k)
      {
        if (crossings[k].along < stop.fraction - alongTolerance)
        {
          stop = { crossings[k].along, crossings[k].line };
        }
      }
    }
    stopped.push_back({ line.a, stop.line == LineStop::NoLine ? line.b : line.a + stop.fraction * d });
    grid.ListInWalkedCells(i, stop.fraction);
    if (meetingPairs)
    {
      // The last walk went past the stop: every cell of the stopped part.
      std::sort(walked.begin(), walked.end());
      for (const std::size_t j : walked)
      {
        if (Near(stopped[i], stopped[j], grid.NearDistance()))
        {
          meetingPairs->emplace_back(j, i);
        }
      }
    }
  }
  return stops;
}

std::vector<std::pair<std::size_t, std::size_t>> MeetingPairs(const std::vector<Segment2>& segments, unsigned threads)
{
  // Every 16th line decides: the choice is one of speed, and a look at each line would
  // cost a skyline's part count 2 %.
  std::size_t sampled = 0;
  std::size_t slanted = 0;
  for (std::size_t i = 0; i < segments.size(); i += 16)
  {
    const Point2 d = segments[i].b - segments[i].a;
    ++sampled;
    slanted += std::min(std::fabs(d.x), std::fabs(d.y)) > 1e-6 * std::max(std::fabs(d.x), std::fabs(d.y)) ? 1 : 0;
  }
  if (4 * slanted < sampled)
  {
    // Boxes of lines along the axes are about their lines: the pairs whose boxes meet are
    // about those that meet, and BoxPairs takes less memory than the grid's entries.
    return BoxPairs(segments);
  }
  // Every segment listed first, so that the segments' pairs can be found on the threads,
  // each with the later segments it meets, in blocks taken by whichever thread is free
  // (the earlier segments meet more), joined in block order.
  LineGrid grid(segments);
  grid.Reserve(2 * segments.size());
  for (std::size_t i = 0; i < segments.size(); ++i)
  {
    grid.ListAlong(i, segments[i]);
  }
  const std::size_t threadCount = ThreadCount(threads, segments.size(), SegmentsPerThread);
  const std::size_t blockCount = (segments.size() + PairBlock - 1) / PairBlock;
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> blockPairs(blockCount);
  std::vector<std::vector<std::size_t>> seen(threadCount); // per thread, the last walk to meet each
  ForEachItem(blockCount, threadCount, [&](std::size_t thread, std::size_t block) {
      std::vector<std::size_t>& met = seen[thread];
      met.resize(segments.size(), segments.size());
      std::vector<std::pair<std::size_t, std::size_t>>& pairs = blockPairs[block];
      for (std::size_t i = block * PairBlock; i < std::min(segments.size(), (block + 1) * PairBlock); ++i)
      {
        const Segment2& s = segments[i];
        const Segment2 box = BoxOf(s);
        const std::size_t found = pairs.size();
        grid.VisitListedAfter(s, i, [&](std::size_t j) {
          if (met[j] == i)
          {
            return;
          }
          met[j] = i;
          if (BoxesMeet(BoxOf(segments[j]), box.a, box.b) && Near(s, segments[j], grid.NearDistance()))
          {
            pairs.emplace_back(i, j);
          }
        });
        std::sort(pairs.begin() + static_cast<std::ptrdiff_t>(found), pairs.end());
      }
    },
    [](std::size_t) {});
  std::size_t total = 0;
  for (const auto& pairs : blockPairs)
  {
    total += pairs.size();
  }
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  pairs.reserve(total);
  for (const auto& block : blockPairs)
  {
    pairs.insert(pairs.end(), block.begin(), block.end());
  }
  return pairs;
}

} // namespace ags
