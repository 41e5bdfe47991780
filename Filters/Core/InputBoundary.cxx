// SPDX-License-Identifier: GPL-3.0-or-later
#include "InputBoundary.h"

#include "InputError.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace ags
{

InputPlace PlaceAtArclength(const std::vector<double>& at, double s, std::size_t hint)
{
  const std::size_t n = at.size() - 1;
  const double length = at.back();
  if (!(s >= 0.0 && s < length)) // fmod costs more than the rest, and changes no such s
  {
    s = std::fmod(s, length);
    if (s < 0.0)
    {
      s += length;
    }
  }
  const auto holds = [&](std::size_t k) { return k < n && at[k] <= s && s < at[k + 1]; };
  std::size_t k = holds(hint) ? hint : hint + 1;
  if (!holds(k))
  {
    // The first point beyond s ends the segment.
    const auto end = static_cast<std::size_t>(std::upper_bound(at.begin(), at.end(), s) - at.begin());
    k = end == 0 ? n - 1 : std::min(end - 1, n - 1);
  }
  const double span = at[k + 1] - at[k];
  return { k, span > 0.0 ? (s - at[k]) / span : 0.0 };
}

InputBoundary::InputBoundary(std::vector<InputBoundaryLoop> loops)
  : Loops(std::move(loops))
{
  for (std::size_t l = 0; l < this->Loops.size(); ++l)
  {
    const InputBoundaryLoop& loop = this->Loops[l];
    const std::size_t n = loop.points.size();
    if (n < 2 || loop.targetSize.size() != n || loop.edgeId.size() != n || loop.frozenCount.size() != n)
    {
      throw InputError("input loop " + std::to_string(l) +
        " has fewer than 2 points or per-segment arrays of the wrong length");
    }
    std::vector<double> at(n + 1, 0.0);
    for (std::size_t k = 0; k < n; ++k)
    {
      at[k + 1] = at[k] + Length(loop.points[(k + 1) % n] - loop.points[k]);
    }
    this->At.push_back(std::move(at));
  }
}

double InputBoundary::Wrap(std::size_t loop, double s) const
{
  const double length = this->LoopLength(loop);
  s = std::fmod(s, length);
  return s < 0.0 ? s + length : s;
}

std::size_t InputBoundary::SegmentAt(std::size_t loop, double s, bool after) const
{
  const std::vector<double>& at = this->At[loop];
  const std::size_t n = this->Loops[loop].points.size();
  s = this->Wrap(loop, s);
  // The first point beyond s (after) or at or beyond it (before) ends the segment.
  const auto it = after ? std::upper_bound(at.begin(), at.end(), s) : std::lower_bound(at.begin(), at.end(), s);
  const std::size_t end = static_cast<std::size_t>(it - at.begin());
  if (end == 0)
  {
    return n - 1; // before the loop's start: its closing segment
  }
  return std::min(end - 1, n - 1);
}

Vec3 InputBoundary::PointAt(std::size_t loop, double s) const
{
  const InputBoundaryLoop& input = this->Loops[loop];
  const std::size_t n = input.points.size();
  const InputPlace place = PlaceAtArclength(this->At[loop], s);
  const std::size_t k = place.segment;
  if (place.t <= 0.0)
  {
    return input.points[k];
  }
  return input.points[k] + place.t * (input.points[(k + 1) % n] - input.points[k]);
}

std::vector<Vec3> InputBoundary::Between(std::size_t loop, double from, double to) const
{
  const InputBoundaryLoop& input = this->Loops[loop];
  const std::size_t n = input.points.size();
  const std::vector<double>& at = this->At[loop];
  from = this->Wrap(loop, from);
  to = this->Wrap(loop, to);
  double span = to - from;
  if (span <= 0.0)
  {
    span += this->LoopLength(loop);
  }
  std::vector<Vec3> polyline{ this->PointAt(loop, from) };
  // Input points strictly inside (from, from + span), walking forward.
  std::size_t k = (this->SegmentAt(loop, from, true) + 1) % n;
  for (std::size_t step = 0; step < n; ++step, k = (k + 1) % n)
  {
    double offset = at[k] - from;
    if (offset <= 0.0)
    {
      offset += this->LoopLength(loop);
    }
    if (offset >= span)
    {
      break;
    }
    polyline.push_back(input.points[k]);
  }
  polyline.push_back(this->PointAt(loop, to));
  return polyline;
}

double InputBoundary::SizeAt(std::size_t loop, double s, bool after) const
{
  return this->Loops[loop].targetSize[this->SegmentAt(loop, s, after)];
}

double InputBoundary::Project(std::size_t loop, const Vec3& p) const
{
  double best = 0.0;
  double bestDistance = -1.0;
  for (std::size_t k = 0; k < this->Loops[loop].points.size(); ++k)
  {
    const SegmentProjection projection = this->ProjectOnSegment(loop, k, p);
    if (bestDistance < 0.0 || projection.distance < bestDistance)
    {
      bestDistance = projection.distance;
      best = projection.arclength;
    }
  }
  return this->Wrap(loop, best);
}

InputBoundary::SegmentProjection InputBoundary::ProjectOnSegment(std::size_t loop, std::size_t k, const Vec3& p) const
{
  const std::vector<Vec3>& points = this->Loops[loop].points;
  const std::vector<double>& at = this->At[loop];
  const Vec3 a = points[k];
  const Vec3 d = points[(k + 1) % points.size()] - a;
  const double span = Dot(d, d);
  const double t = span > 0.0 ? std::clamp(Dot(p - a, d) / span, 0.0, 1.0) : 0.0;
  return { Length(a + t * d - p), at[k] + t * (at[k + 1] - at[k]) };
}

void InputBoundary::Follow(std::size_t loop, double from, double to, const std::vector<Vec3>& points,
  std::vector<double>& arclengths) const
{
  arclengths.clear();
  if (points.empty())
  {
    return; // the common case between a mesh's vertices: no search at all
  }
  const std::size_t n = this->Loops[loop].points.size();
  const std::vector<double>& at = this->At[loop];
  const double length = this->LoopLength(loop);
  from = this->Wrap(loop, from);
  to = this->Wrap(loop, to);
  const std::size_t first = this->SegmentAt(loop, from, true);
  // The segments from the one holding `from` to the one holding `to`; round the whole loop,
  // the first one again when `from` is inside it.
  std::size_t steps = (this->SegmentAt(loop, to, false) + n - first) % n + 1;
  if (to == from)
  {
    steps = at[first] == from ? n : n + 1;
  }
  std::size_t cursor = 0;
  for (const Vec3& p : points)
  {
    // The points were placed on these segments: rounding is all that keeps them off.
    const double tolerance = 1e-9 * (length + Length(p));
    double bestDistance = -1.0;
    double bestArclength = 0.0;
    std::size_t best = cursor;
    for (std::size_t i = cursor; i < steps; ++i)
    {
      const SegmentProjection projection = this->ProjectOnSegment(loop, (first + i) % n, p);
      if (bestDistance < 0.0 || projection.distance < bestDistance)
      {
        bestDistance = projection.distance;
        bestArclength = projection.arclength;
        best = i;
      }
      if (projection.distance <= tolerance)
      {
        break;
      }
    }
    cursor = best;
    arclengths.push_back(this->Wrap(loop, bestArclength));
  }
}

BoundarySpan InputBoundary::Span(std::size_t loop, double from, double to) const
{
  const InputBoundaryLoop& input = this->Loops[loop];
  const std::size_t n = input.points.size();
  BoundarySpan span;
  const std::size_t first = this->SegmentAt(loop, from, true);
  const std::size_t last = this->SegmentAt(loop, to, false);
  for (std::size_t k = first;; k = (k + 1) % n)
  {
    if (span.edgeIds.empty() || span.edgeIds.back() != input.edgeId[k])
    {
      span.edgeIds.push_back(input.edgeId[k]);
    }
    if (input.frozenCount[k] > 0)
    {
      span.frozenEdge = input.edgeId[k];
      span.frozenCount = input.frozenCount[k];
    }
    if (k == last)
    {
      break;
    }
  }
  // Frozen is all or nothing: the span must lie inside one input cell.
  span.partlyFrozen = span.frozenEdge >= 0 && span.edgeIds.size() > 1;
  return span;
}

} // namespace ags
