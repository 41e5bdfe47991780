// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file InputBoundary.h
 * @brief The input's own loops, as stage 1 passes them on: where a boundary node really
 * lies (stage 1's chords cut across the input points of faceted arcs), the target size
 * and frozen count of each input edge.
 *
 * Positions along a loop are arclengths from its first point in stage 1's direction
 * (outer loops counter-clockwise, holes clockwise), as in the `BoundaryParameter` point
 * array; they wrap around at the loop's length.
 */
#ifndef ags_InputBoundary_h
#define ags_InputBoundary_h

#include "Geometry.h"

#include <cstddef>
#include <vector>

namespace ags
{

/// Where a point lies on its loop's input polyline: on segment `segment` (from the loop's
/// input point `segment` to the next, counted in loop order from the loop's first node),
/// at fraction `t` of it.
struct InputPlace
{
  std::size_t segment = 0;
  double t = 0.0;
};

/// The place of arclength s (wrapped into [0, length)) on a closed polyline whose points
/// lie at arclengths `at` (one per point from the first, then the length): the segment k
/// with at[k] <= s < at[k + 1], t exactly 0 at a point's own arclength. Segment `hint` and
/// the one after it are tried before a search: places looked up in order along a loop of
/// 10^5 points are found without one.
InputPlace PlaceAtArclength(const std::vector<double>& at, double s, std::size_t hint = 0);

struct InputBoundaryLoop
{
  std::vector<Vec3> points;        ///< the closing point not repeated
  std::vector<double> targetSize;  ///< per segment (k to k + 1); 0 = the global size
  std::vector<long long> edgeId;   ///< per segment: the input cell (CAD edge) it is from
  std::vector<int> frozenCount;    ///< per segment: its input cell's frozen count, 0 free
};

/// The input edges met along [from, to] of a loop, with their frozen counts.
struct BoundarySpan
{
  std::vector<long long> edgeIds;  ///< in order, each once
  long long frozenEdge = -1;       ///< the frozen input cell the span lies in, if any
  int frozenCount = 0;
  bool partlyFrozen = false;       ///< a frozen input cell ends inside the span
};

class InputBoundary
{
public:
  explicit InputBoundary(std::vector<InputBoundaryLoop> loops);

  std::size_t LoopCount() const { return this->Loops.size(); }
  double LoopLength(std::size_t loop) const { return this->At[loop].back(); }
  /// The point at arclength s (wrapped into [0, length)).
  Vec3 PointAt(std::size_t loop, double s) const;
  /// The polyline from arclength `from` forward to `to` (wrapping past the loop's end;
  /// the whole loop when they are equal): its two ends and every input point between.
  std::vector<Vec3> Between(std::size_t loop, double from, double to) const;
  /// The target size of the segment just after (forward) or just before arclength s;
  /// 0 where the input gave none.
  double SizeAt(std::size_t loop, double s, bool after) const;
  /// The arclength of the loop's point nearest p.
  double Project(std::size_t loop, const Vec3& p) const;
  /// The arclengths of `points` that lie on the loop one after another forward from
  /// arclength `from` to `to` (the whole loop when they are equal), as a mesh edge's nodes
  /// do: each on the first segment it lies on from the previous one's, or the nearest.
  /// Written into `arclengths` (its memory reused: a mesh boundary has 10^5 such runs).
  void Follow(std::size_t loop, double from, double to, const std::vector<Vec3>& points,
    std::vector<double>& arclengths) const;
  /// The input edges and frozen counts along [from, to] forward.
  BoundarySpan Span(std::size_t loop, double from, double to) const;

private:
  /// The point of segment k (from point k to the next) nearest p: its distance from p and
  /// its arclength (not wrapped).
  struct SegmentProjection
  {
    double distance;
    double arclength;
  };
  SegmentProjection ProjectOnSegment(std::size_t loop, std::size_t k, const Vec3& p) const;
  std::size_t SegmentAt(std::size_t loop, double s, bool after) const;
  double Wrap(std::size_t loop, double s) const;

  std::vector<InputBoundaryLoop> Loops;
  std::vector<std::vector<double>> At; ///< per loop: the arclength of each point, then the length
};

} // namespace ags

#endif
