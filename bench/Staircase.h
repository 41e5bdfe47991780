// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file Staircase.h
 * @brief A rectilinear staircase face for benchmarks: k steps of rise and run `step`, one
 * reflex vertex between each two, whose split lines run up to half the face across (a
 * skyline's run a bar's height).
 */
#ifndef ags_bench_Staircase_h
#define ags_bench_Staircase_h

#include "Geometry.h"

#include <cstddef>
#include <vector>

namespace ags
{
namespace bench
{

/// Counter-clockwise: the base (0, 0)-(k step, 0), then up and left step by step to
/// (0, k step), then down: 2k + 2 vertices, k - 1 of them reflex.
inline std::vector<Point2> Staircase(std::size_t steps, double step = 20.0)
{
  std::vector<Point2> points;
  points.reserve(2 * steps + 2);
  const double k = static_cast<double>(steps);
  points.push_back({ 0.0, 0.0 });
  points.push_back({ k * step, 0.0 });
  for (std::size_t i = 0; i < steps; ++i)
  {
    const double x = (k - static_cast<double>(i)) * step;
    const double y = static_cast<double>(i + 1) * step;
    points.push_back({ x, y });
    points.push_back({ x - step, y });
  }
  points.pop_back(); // (0, k step) ends the last step and starts the way down
  points.push_back({ 0.0, k * step });
  return points;
}

} // namespace bench
} // namespace ags

#endif
