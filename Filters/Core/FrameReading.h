// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file FrameReading.h
 * @brief Points read into the 2D coordinates of a face frame found before them: stage 1
 * finds each face's frame, records it, and the later stages read their points with it.
 *
 * A recorded frame saves each later stage the frame's computation (two passes with a square
 * root per point over the face's largest loop) and keeps the stages in one set of 2D
 * coordinates. Its points may have moved since it was recorded (a transform between two
 * stages): they are then off its plane, and read with it they would be flattened onto the
 * old plane unseen. PlaneReader measures that as it reads, so a stage can refuse them.
 */
#ifndef ags_FrameReading_h
#define ags_FrameReading_h

#include "Faces.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace ags
{

/// BuildFaces' tolerances for one loop, as fractions of its bounding-box diagonal: the
/// distance of a point from the loop's plane, and the gap of consecutive points that makes
/// them duplicates.
constexpr double PlanarityTolerance = 1e-6;
constexpr double DuplicateTolerance = 1e-12;
/// How far off a recorded frame's plane PlaneReader accepts points, as a fraction of their
/// extent: BuildFaces lets each loop's points lie PlanarityTolerance off its own plane, and a
/// hole's plane lie as much off the outer loop's and turn by a sine of 1e-6, which adds up
/// to 3e-6 of the face's extent. Moved points lie much further off.
constexpr double RecordedPlaneTolerance = 1e-5;

/// Reads points into a frame's plane coordinates, noting how far off its plane they lie and
/// whether each is finite. Readers of parts of a point set on several threads are merged.
class PlaneReader
{
public:
  explicit PlaneReader(const PlaneFrame& frame)
    : Frame(frame)
  {
  }

  /// p in the frame's plane coordinates (exactly PlaneFrame::ToPlane).
  Point2 operator()(const Vec3& p)
  {
    const Point2 q = this->Frame.ToPlane(p);
    const double offset = std::fabs(Dot(p - this->Frame.origin, this->Frame.normal));
    if (!(std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(offset)))
    {
      this->AllFinite = false;
      return q;
    }
    this->Low = { std::min(this->Low.x, q.x), std::min(this->Low.y, q.y) };
    this->High = { std::max(this->High.x, q.x), std::max(this->High.y, q.y) };
    this->LargestOffset = std::max(this->LargestOffset, offset);
    return q;
  }

  void Merge(const PlaneReader& other);

  /// Throws InputError naming `what` ("loop 3 of face 0") when a point read was not finite
  /// or lies off the frame's plane by more than RecordedPlaneTolerance of the points' extent
  /// in it: `recordName` names the record and who wrote it, for the message.
  void Check(const std::string& what, const std::string& recordName) const;

private:
  PlaneFrame Frame;
  Point2 Low{ HUGE_VAL, HUGE_VAL };
  Point2 High{ -HUGE_VAL, -HUGE_VAL };
  double LargestOffset = 0.0;
  bool AllFinite = true;
};

/// Throws InputError naming `name` when two consecutive points of the closed loop `points`
/// (2D, read with a recorded frame) lie within DuplicateTolerance of its extent, as
/// BuildFaces refuses a loop: a zero-length segment has no direction to turn by. The message
/// names the place in space by `placeName`.
void CheckNoDuplicatePoints(
  const std::string& name, const std::vector<Point2>& points, const PlaceNamer& placeName);

} // namespace ags

#endif
