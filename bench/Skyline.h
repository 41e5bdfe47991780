// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file Skyline.h
 * @brief Rectilinear skyline faces for benchmarks: bars of unit width and random integer
 * heights on a common base; about half of the vertices are reflex.
 */
#ifndef ags_bench_Skyline_h
#define ags_bench_Skyline_h

#include "Geometry.h"

#include <cstddef>
#include <random>
#include <vector>

namespace ags
{
namespace bench
{

/// A counter-clockwise skyline with exactly `vertexCount` vertices (rounded up to even,
/// at least 4): the base, then bars whose heights differ from their neighbours'.
inline std::vector<Point2> Skyline(std::size_t vertexCount, unsigned seed = 1)
{
  const std::size_t bars = vertexCount < 4 ? 1 : (vertexCount - 2 + 1) / 2;
  std::mt19937 random(seed);
  std::uniform_int_distribution<int> height(1, 9);
  std::vector<double> heights;
  heights.reserve(bars);
  for (std::size_t i = 0; i < bars; ++i)
  {
    int h = height(random);
    while (!heights.empty() && h == heights.back())
    {
      h = height(random);
    }
    heights.push_back(h);
  }
  std::vector<Point2> points;
  points.reserve(2 * bars + 2);
  const double width = 1.0;
  points.push_back({ 0.0, 0.0 });
  points.push_back({ width * static_cast<double>(bars), 0.0 });
  for (std::size_t i = bars; i-- > 0;)
  {
    points.push_back({ width * static_cast<double>(i + 1), heights[i] });
    points.push_back({ width * static_cast<double>(i), heights[i] });
  }
  return points;
}

} // namespace bench
} // namespace ags

#endif
