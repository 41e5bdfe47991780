// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file Plates.h
 * @brief Plates with holes for benchmarks: a square plate with k x k holes, and a round
 * plate of many vertices with rows of holes; square holes (reflex corners) or 24-gons
 * (smooth, each bridged).
 */
#ifndef ags_bench_Plates_h
#define ags_bench_Plates_h

#include "Geometry.h"

#include <cmath>
#include <cstddef>
#include <vector>

namespace ags
{
namespace bench
{

/// A hole centred at `centre`: a square of side 4, or a 24-gon of radius 2 (smooth: no
/// corners at the default feature angle).
inline std::vector<Point2> HoleOutline(const Point2& centre, bool round)
{
  std::vector<Point2> hole;
  const int corners = round ? 24 : 4;
  for (int c = 0; c < corners; ++c)
  {
    const double angle = 2.0 * Pi * (c + 0.5) / corners;
    const double radius = round ? 2.0 : 2.0 * std::sqrt(2.0);
    hole.push_back({ centre.x + radius * std::cos(angle), centre.y + radius * std::sin(angle) });
  }
  return hole;
}

constexpr double HolePitch = 10.0;

/// A square plate with k x k holes, HolePitch apart.
inline std::vector<std::vector<Point2>> PlateWithHoles(std::size_t k, bool round)
{
  const double side = HolePitch * static_cast<double>(k + 1);
  std::vector<std::vector<Point2>> loops{ { { 0, 0 }, { side, 0 }, { side, side }, { 0, side } } };
  for (std::size_t i = 0; i < k; ++i)
  {
    for (std::size_t j = 0; j < k; ++j)
    {
      loops.push_back(HoleOutline(
        { HolePitch * static_cast<double>(i + 1), HolePitch * static_cast<double>(j + 1) }, round));
    }
  }
  return loops;
}

/// A round plate, a regular polygon of `outerVertices` vertices, with `holes` holes
/// HolePitch apart in rows of ceil(sqrt(holes)), the rows centred on the plate's centre.
inline std::vector<std::vector<Point2>> RoundPlateWithHoles(
  std::size_t outerVertices, std::size_t holes, bool round)
{
  const std::size_t columns = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(holes))));
  const std::size_t rows = (holes + columns - 1) / columns;
  const double halfWidth = 0.5 * HolePitch * static_cast<double>(columns - 1);
  const double halfHeight = 0.5 * HolePitch * static_cast<double>(rows - 1);
  // A pitch of margin between the farthest hole's centre and the rim.
  const double radius = std::hypot(halfWidth, halfHeight) + HolePitch;
  std::vector<std::vector<Point2>> loops(1);
  loops[0].reserve(outerVertices);
  for (std::size_t i = 0; i < outerVertices; ++i)
  {
    const double angle = 2.0 * Pi * static_cast<double>(i) / static_cast<double>(outerVertices);
    loops[0].push_back({ radius * std::cos(angle), radius * std::sin(angle) });
  }
  for (std::size_t h = 0; h < holes; ++h)
  {
    loops.push_back(HoleOutline({ HolePitch * static_cast<double>(h % columns) - halfWidth,
                                  HolePitch * static_cast<double>(h / columns) - halfHeight },
      round));
  }
  return loops;
}

/// Round holes at a size fine enough for them to be smooth bends, not concave.
inline double HoleElementSize(bool round)
{
  return round ? 0.5 : 2.0;
}

/// Round holes are left unsplit, so that every one needs a bridge of its own.
inline int HoleSplits(bool round)
{
  return round ? 0 : 4;
}

} // namespace bench
} // namespace ags

#endif
