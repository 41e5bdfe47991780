// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file Geometry.h
 * @brief Plain 2D/3D points and vector helpers shared by the VTK-free core.
 */
#ifndef ags_Geometry_h
#define ags_Geometry_h

#include <cmath>

namespace ags
{

struct Point2
{
  double x = 0.0;
  double y = 0.0;
};

struct Vec3
{
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
};

inline Point2 operator+(Point2 a, Point2 b) { return { a.x + b.x, a.y + b.y }; }
inline Point2 operator-(Point2 a, Point2 b) { return { a.x - b.x, a.y - b.y }; }
inline Point2 operator*(double s, Point2 a) { return { s * a.x, s * a.y }; }
inline double Dot(Point2 a, Point2 b) { return a.x * b.x + a.y * b.y; }
inline double Cross(Point2 a, Point2 b) { return a.x * b.y - a.y * b.x; }
// sqrt rather than std::hypot: hypot's overflow guard costs more than it is worth here.
inline double Length(Point2 a) { return std::sqrt(a.x * a.x + a.y * a.y); }
/// |sin| and |cos| of the angle between two non-zero directions (either way round).
/// v turned counter-clockwise by `radians`.
inline Point2 Rotated(Point2 v, double radians)
{
  const double c = std::cos(radians);
  const double s = std::sin(radians);
  return { c * v.x - s * v.y, s * v.x + c * v.y };
}
inline double SineBetween(Point2 a, Point2 b) { return std::fabs(Cross(a, b)) / (Length(a) * Length(b)); }
inline double CosineBetween(Point2 a, Point2 b) { return std::fabs(Dot(a, b)) / (Length(a) * Length(b)); }

inline Vec3 operator+(Vec3 a, Vec3 b) { return { a.x + b.x, a.y + b.y, a.z + b.z }; }
inline Vec3 operator-(Vec3 a, Vec3 b) { return { a.x - b.x, a.y - b.y, a.z - b.z }; }
inline Vec3 operator*(double s, Vec3 a) { return { s * a.x, s * a.y, s * a.z }; }
inline double Dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 Cross(Vec3 a, Vec3 b)
{
  return { a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x };
}
inline double Length(Vec3 a) { return std::sqrt(Dot(a, a)); }

constexpr double Pi = 3.14159265358979323846;
inline double Degrees(double radians) { return radians * 180.0 / Pi; }

/// Angle in degrees, in [0, 360), swept counter-clockwise from direction `from` to `to`.
inline double CounterClockwiseAngle(Point2 from, Point2 to)
{
  double angle = Degrees(std::atan2(Cross(from, to), Dot(from, to)));
  return angle < 0.0 ? angle + 360.0 : angle;
}

/// A cheap stand-in for CounterClockwiseAngle: in [0, 4), one per quarter turn, and
/// monotone in the true angle, so that it compares the same way without a trigonometric call.
inline double PseudoAngle(Point2 from, Point2 to)
{
  const double x = Dot(from, to);
  const double y = Cross(from, to);
  const double sum = std::fabs(x) + std::fabs(y);
  if (sum == 0.0)
  {
    return 0.0;
  }
  return y >= 0.0 ? 1.0 - x / sum : 3.0 + x / sum;
}

/// The PseudoAngle of an angle given in degrees.
inline double PseudoAngleOfDegrees(double degrees)
{
  const double radians = degrees * Pi / 180.0;
  return PseudoAngle({ 1.0, 0.0 }, { std::cos(radians), std::sin(radians) });
}

/// Unsigned angle in degrees, in [0, 180], between two directions.
inline double TurnAngle(Point2 from, Point2 to)
{
  return Degrees(std::atan2(std::fabs(Cross(from, to)), Dot(from, to)));
}

} // namespace ags

#endif
