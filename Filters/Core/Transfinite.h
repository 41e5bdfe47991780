// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file Transfinite.h
 * @brief Transfinite interpolation (a linear Coons patch) of a four-sided patch from its
 * boundary nodes, and a constrained smoother for the interior nodes of poor patches.
 */
#ifndef ags_Transfinite_h
#define ags_Transfinite_h

#include "Geometry.h"
#include "Progress.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace ags
{

/// A quad's node ids, counter-clockwise: 32-bit, half the memory of 10^7 quads' 64-bit ids
/// (MeshSubmap refuses a face of more nodes than they can name).
using Quad = std::array<std::uint32_t, 4>;

/// What FillPatch made: the index of its first interior node, and whether one of its quads
/// has a scaled Jacobian below the threshold it was given.
struct FilledPatch
{
  std::size_t firstNode = 0;
  bool anyBelow = false;
};

/// Fills the patch bounded by four sides of node ids, each listed from its start corner to
/// its end corner, counter-clockwise: sides[0] and sides[2] have the same number of nodes,
/// and so have sides[1] and sides[3]; sides[k].back() == sides[k + 1].front(). Interior
/// nodes are appended to `nodes`, cells to `quads` (counter-clockwise). Node (i, j) lies
/// where the line joining the i-th nodes of sides 0 and 2 meets the line joining the j-th
/// nodes of sides 3 and 1, in the patch's arclength parameters, blended by the Coons
/// formula: on a rectangle whose opposite nodes line up the grid is exactly straight.
/// Checks, row by row as it fills them (stopping at the first), whether a quad has a
/// scaled Jacobian below `threshold` (the smoother's: 0 finds the flat and inverted ones),
/// without a square root per corner where the threshold is positive. A large patch reports
/// its progress every few dozen rows; throws Aborted when `progress` asks to stop.
FilledPatch FillPatch(const std::array<std::vector<std::size_t>, 4>& sides, std::vector<Point2>& nodes,
  std::vector<Quad>& quads, double threshold, const ProgressCallback& progress = {});

/// The scaled Jacobian of a 2D quad (Verdict's definition: the smallest corner cross
/// product over the product of its edge lengths; 1 for a square, ≤ 0 when inverted).
double QuadScaledJacobian(const Point2& a, const Point2& b, const Point2& c, const Point2& d);

/// Whether the quad is flat or inverted: its scaled Jacobian is 0 or below.
bool IsFlatOrInverted(const std::vector<Point2>& nodes, const Quad& quad);

/// How many of the quads [first, end) are flat or inverted.
std::size_t FlatOrInvertedQuads(
  const std::vector<Point2>& nodes, const std::vector<Quad>& quads, std::size_t first, std::size_t end);

/// The smallest scaled Jacobian of the quads.
double MinimumScaledJacobian(const std::vector<Point2>& nodes, const std::vector<Quad>& quads);

/// Smart Laplacian smoothing of the nodes `movable` (ascending ids) over the quads: a
/// node moves to the centroid of its neighbours only where that raises (or keeps) the
/// smallest scaled Jacobian of its cells, so good cells are never made worse. A node with
/// an inverted cell that the centroid does not untangle moves instead to where the smallest
/// corner area of its cells is largest (a linear program: local optimization-based
/// untangling), whatever that does to their scaled Jacobians, which the centroids after it
/// raise again. A node whose cells have not changed since its last step is not visited
/// again. The work stops at `workBudget` node
/// steps (an untangling step counts as the dozens of centroid steps it costs): the
/// centroids first get half of it, the untangling and the centroids after it the rest.
/// Returns, per node of `movable`, whether it moved.
std::vector<bool> SmoothInterior(std::vector<Point2>& nodes, const std::vector<std::size_t>& movable,
  const std::vector<Quad>& quads, int iterations,
  std::size_t workBudget = std::numeric_limits<std::size_t>::max());

} // namespace ags

#endif
