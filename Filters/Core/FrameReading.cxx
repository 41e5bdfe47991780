// SPDX-License-Identifier: GPL-3.0-or-later
#include "FrameReading.h"

#include "InputError.h"

#include <sstream>

namespace ags
{

void PlaneReader::Merge(const PlaneReader& other)
{
  this->Low = { std::min(this->Low.x, other.Low.x), std::min(this->Low.y, other.Low.y) };
  this->High = { std::max(this->High.x, other.High.x), std::max(this->High.y, other.High.y) };
  this->LargestOffset = std::max(this->LargestOffset, other.LargestOffset);
  this->AllFinite = this->AllFinite && other.AllFinite;
}

void PlaneReader::Check(const std::string& what, const std::string& recordName) const
{
  if (!this->AllFinite)
  {
    throw InputError(what + " has a point with a non-finite coordinate");
  }
  const double extent = this->Low.x <= this->High.x ? Length(this->High - this->Low) : 0.0;
  if (this->LargestOffset > RecordedPlaneTolerance * extent)
  {
    std::ostringstream s;
    s << what << " lies off the plane of its frame in " << recordName << ": a point is "
      << this->LargestOffset << " from it, more than " << RecordedPlaneTolerance << " of the "
      << "points' extent " << extent << " (were the points moved after the frame was recorded?)";
    throw InputError(s.str());
  }
}

void CheckNoDuplicatePoints(
  const std::string& name, const std::vector<Point2>& points, const PlaceNamer& placeName)
{
  Point2 low{ HUGE_VAL, HUGE_VAL };
  Point2 high{ -HUGE_VAL, -HUGE_VAL };
  double smallestGap = HUGE_VAL; // squared
  std::size_t at = 0;
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    const Point2 p = points[i];
    low = { std::min(low.x, p.x), std::min(low.y, p.y) };
    high = { std::max(high.x, p.x), std::max(high.y, p.y) };
    const Point2 gap = points[i + 1 < points.size() ? i + 1 : 0] - p;
    const double squared = Dot(gap, gap);
    if (squared < smallestGap)
    {
      smallestGap = squared;
      at = i;
    }
  }
  const double extent = points.empty() ? 0.0 : Length(high - low);
  const double gap = std::sqrt(smallestGap);
  if (gap <= DuplicateTolerance * extent)
  {
    std::ostringstream s;
    s << name << " has duplicate consecutive points " << at << " and "
      << (at + 1 < points.size() ? at + 1 : 0) << " at " << PlaceOf(placeName, points[at]) << ": "
      << gap << " apart, within " << DuplicateTolerance << " of the loop's size " << extent;
    throw InputError(s.str());
  }
}

} // namespace ags
