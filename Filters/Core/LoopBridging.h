// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file LoopBridging.h
 * @brief Multiloop faces (paper 5.5, Fig. 9 and 12): smooth holes split by virtual reflex
 * vertices along the face's principal directions, and bridges that join every hole to the
 * outer loop, so that the notch diagram is built on one joined loop.
 */
#ifndef ags_LoopBridging_h
#define ags_LoopBridging_h

#include "Concavity.h"
#include "FaceBoundary.h"
#include "NotchDiagram.h"

#include <vector>

namespace ags
{

/// The face's principal direction in its 2D frame: the dominant direction of its outer
/// loop's segments modulo 90°, weighted by length (x for an axis-aligned rectangle).
Point2 PrincipalDirection(const MarkedLoop& outer);

/// Splits every smooth hole (one without corners) with `splits` virtual reflex vertices,
/// where rays from the hole's centroid along the principal direction and its turns by
/// 360°/splits meet the hole; virtual reflex vertices stage 1 put on that hole go. A hole
/// with corners but neither a reflex nor a virtual reflex vertex is split the same way, its
/// corners kept (a split on a corner takes its place). With splits == 0 nothing changes.
void SplitSmoothHoles(MarkedFace& face, int splits);

/// Bridges joining every hole to the outer loop, where the split lines do not already: the
/// split lines between two loops join them first, then bridges complete a spanning tree
/// over the loops, chosen by the split-line factor (eqn 5) from node pairs a grid search
/// finds near each hole. A bridge is straight, runs inside the face, touches no loop but at
/// its ends, crosses no split line and no other bridge, and no node ends two bridges.
/// Throws InputError naming a hole that cannot be joined.
std::vector<SplitLine> JoinLoops(const FaceBoundary& boundary, const NotchDiagramOptions& options,
  const std::vector<SplitLine>& splitLines);

} // namespace ags

#endif
