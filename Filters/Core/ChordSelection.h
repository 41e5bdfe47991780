// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file ChordSelection.h
 * @brief The combinatorial heart of the minimum partition of a rectilinear face into
 * rectangles: a largest set of chords no two of which meet, from a maximum matching of
 * the bipartite graph of meeting horizontal and vertical chords (König's theorem).
 */
#ifndef ags_ChordSelection_h
#define ags_ChordSelection_h

#include <cstddef>
#include <utility>
#include <vector>

namespace ags
{

/// Horizontal chords are numbered 0 .. horizontalCount − 1 and vertical chords
/// 0 .. verticalCount − 1; `meetings` lists each (horizontal, vertical) pair that crosses or
/// shares an end (two chords of one direction never meet). Returns whether each chord is in
/// a largest set of chords no two of which meet: horizontal chords first, then vertical.
std::vector<bool> LargestDisjointChords(std::size_t horizontalCount, std::size_t verticalCount,
  const std::vector<std::pair<std::size_t, std::size_t>>& meetings);

} // namespace ags

#endif
