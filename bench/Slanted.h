// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file Slanted.h
 * @brief Faces whose edges and split lines are slanted, for benchmarks: a sawtooth (a
 * strip whose top is a row of 45-degree teeth, a reflex vertex of 270 degrees in each
 * valley) and a star (spikes around a circle, a reflex vertex between each two).
 */
#ifndef ags_bench_Slanted_h
#define ags_bench_Slanted_h

#include "Geometry.h"

#include <cmath>
#include <cstddef>
#include <vector>

namespace ags
{
namespace bench
{

/// Counter-clockwise: the base (0, 0)-(teeth width, 0), then right to left over the teeth,
/// each `width` wide and width / 2 high on a strip `width` high: 2 teeth + 3 vertices,
/// teeth - 1 of them reflex.
inline std::vector<Point2> Sawtooth(std::size_t teeth, double width = 20.0)
{
  std::vector<Point2> points;
  points.reserve(2 * teeth + 3);
  const double k = static_cast<double>(teeth);
  points.push_back({ 0.0, 0.0 });
  points.push_back({ k * width, 0.0 });
  for (std::size_t i = 0; i < teeth; ++i)
  {
    const double x = (k - static_cast<double>(i)) * width;
    points.push_back({ x, width }); // a valley (reflex but at the ends)
    points.push_back({ x - 0.5 * width, 1.5 * width }); // a tip
  }
  points.push_back({ 0.0, width });
  return points;
}

/// Counter-clockwise: `spikes` spikes around a circle on which they stand `width` apart,
/// each `width` high: 2 spikes vertices, the spikes' feet reflex.
inline std::vector<Point2> Star(std::size_t spikes, double width = 20.0)
{
  std::vector<Point2> points;
  points.reserve(2 * spikes);
  const double n = static_cast<double>(spikes);
  const double inner = n * width / (2.0 * Pi);
  for (std::size_t i = 0; i < spikes; ++i)
  {
    const double foot = 2.0 * Pi * static_cast<double>(i) / n;
    const double tip = foot + Pi / n;
    points.push_back({ inner * std::cos(foot), inner * std::sin(foot) });
    points.push_back({ (inner + width) * std::cos(tip), (inner + width) * std::sin(tip) });
  }
  return points;
}

} // namespace bench
} // namespace ags

#endif
