// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file StoppedLines.h
 * @brief Lines stopped, in order, at their first crossing with an earlier line as already
 * stopped: the dent and minimum-rectangle diagrams' edge extensions (paper 4.2: extensions
 * stop where they meet the boundary or each other); and the pairs of such lines that meet.
 */
#ifndef ags_StoppedLines_h
#define ags_StoppedLines_h

#include "SegmentGrid.h"

#include <cstddef>
#include <utility>
#include <vector>

namespace ags
{

/// Where a line stops.
struct LineStop
{
  static constexpr std::size_t NoLine = static_cast<std::size_t>(-1);
  double fraction = 1.0;     ///< the stop, as a fraction of the line from its start (1: its end)
  std::size_t line = NoLine; ///< the earlier line it stops on, else NoLine
};

/// Stops each line i, in order, at its first crossing with a line j < i as already stopped,
/// other than a line from the same origin (the other extension of a reflex vertex): a
/// crossing strictly inside both, by exact predicates (lines that merely share an end do
/// not stop each other), more than `tolerance` (a length) from the ends of both. Of
/// crossings within the tolerance of each other along line i, the one the earlier grid of
/// the full lines reported first is kept, as before (SegmentGrid::VisitRank): the result
/// is that of visiting every earlier line whose box meets line i's in that order, taking a
/// crossing when it lies more than the tolerance before the one taken so far.
/// Cost: the grid cells each line's stopped part passes through and the stopped lines
/// listed there; on a star, whose extensions all run across its core, not every pair.
/// With `meetingPairs`, also every pair (j, i), j < i, of the lines as stopped that cross
/// or come within rounding of each other (as MeetingPairs keeps them), by i and then j:
/// each line's walk passes every earlier line its stopped part meets, so the part count
/// needs no search of its own.
std::vector<LineStop> StopAtEarlierLines(const std::vector<Segment2>& lines,
  const std::vector<std::size_t>& origins, double tolerance,
  std::vector<std::pair<std::size_t, std::size_t>>* meetingPairs = nullptr);

/// Every pair (i, j), i < j, of segments that meet or come within rounding of each other
/// (and whose closed boxes meet), in increasing order: of BoxPairs' pairs, those that may
/// meet. For lines that seldom cross, such as stopped ones, slanted: the boxes of a star's
/// lines, which run across its core, meet for most pairs; a grid of the cells each passes
/// through meets a line's neighbours only. Where most segments (three in four of every
/// 16th) run along an axis (within 1e-6 of their length: a rectilinear face's, rounded by
/// its placement), their boxes are about their segments: BoxPairs.
/// On `threads` threads (0: one per core; a few thousand segments each at least); the pairs
/// do not depend on it.
std::vector<std::pair<std::size_t, std::size_t>> MeetingPairs(
  const std::vector<Segment2>& segments, unsigned threads);

} // namespace ags

#endif
