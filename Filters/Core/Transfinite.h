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
#include <limits>
#include <vector>

namespace ags
{

using Quad = std::array<std::size_t, 4>;

/// Fills the patch bounded by four sides of node ids, each listed from its start corner to
/// its end corner, counter-clockwise: sides[0] and sides[2] have the same number of nodes,
/// and so have sides[1] and sides[3]; sides[k].back() == sides[k + 1].front(). Interior
/// nodes are appended to `nodes`, cells to `quads` (counter-clockwise). Node (i, j) lies
/// where the line joining the i-th nodes of sides 0 and 2 meets the line joining the j-th
/// nodes of sides 3 and 1, in the patch's arclength parameters, blended by the Coons
/// formula: on a rectangle whose opposite nodes line up the grid is exactly straight.
/// Returns the index of the first interior node appended. A large patch reports its
/// progress every few dozen rows; throws Aborted when `progress` asks to stop.
std::size_t FillPatch(const std::array<std::vector<std::size_t>, 4>& sides,
  std::vector<Point2>& nodes, std::vector<Quad>& quads, const ProgressCallback& progress = {});

/// The scaled Jacobian of a 2D quad (Verdict's definition: the smallest corner cross
/// product over the product of its edge lengths; 1 for a square, ≤ 0 when inverted).
double QuadScaledJacobian(const Point2& a, const Point2& b, const Point2& c, const Point2& d);

/// The smallest scaled Jacobian of the quads.
double MinimumScaledJacobian(const std::vector<Point2>& nodes, const std::vector<Quad>& quads);

/// Whether a quad from `firstQuad` on has a scaled Jacobian below `threshold` (without a
/// square root per corner, and stopping at the first: patches are checked this way).
bool AnyScaledJacobianBelow(const std::vector<Point2>& nodes, const std::vector<Quad>& quads,
  std::size_t firstQuad, double threshold);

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
