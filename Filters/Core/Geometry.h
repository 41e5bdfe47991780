// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file Geometry.h
 * @brief Plain 2D/3D points and vector helpers shared by the VTK-free core.
 */
#ifndef ags_Geometry_h
#define ags_Geometry_h

#include <cmath>
#include <cstdint>
#include <cstring>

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

/// std::atan2(y, x), with the axis directions answered without the call, exactly as atan2
/// answers them (C99 Annex F: +-pi/2 on the y axis, +-0 or +-pi on the x axis): on
/// rectilinear faces they are most of the calls.
inline double Atan2(double y, double x)
{
  if (x == 0.0 && y != 0.0)
  {
    return y > 0.0 ? 0.5 * Pi : -0.5 * Pi;
  }
  if (y == 0.0 && x != 0.0)
  {
    return x > 0.0 ? y : std::copysign(Pi, y);
  }
  return std::atan2(y, x);
}

/// {std::cos, std::sin} of `radians`, remembered for the last arguments each thread asked
/// for (by their bits: -0 and +0 differ): on rectilinear faces a few angles come back at
/// every node, and the calls were half of the per-node set-up of stage 2's search.
inline Point2 CosSin(double radians)
{
  struct Remembered
  {
    std::uint64_t bits = 0; // +0, whose cos and sin are below
    Point2 value{ 1.0, 0.0 };
  };
  thread_local Remembered remembered[16];
  std::uint64_t bits;
  std::memcpy(&bits, &radians, sizeof bits);
  Remembered& slot = remembered[(bits * 0x9E3779B97F4A7C15ull) >> 60];
  if (slot.bits != bits)
  {
    slot = { bits, { std::cos(radians), std::sin(radians) } };
  }
  return slot.value;
}

/// v turned counter-clockwise by `radians`.
inline Point2 Rotated(Point2 v, double radians)
{
  const Point2 cosSin = CosSin(radians);
  return { cosSin.x * v.x - cosSin.y * v.y, cosSin.y * v.x + cosSin.x * v.y };
}

/// Angle in degrees, in [0, 360), swept counter-clockwise from direction `from` to `to`.
inline double CounterClockwiseAngle(Point2 from, Point2 to)
{
  double angle = Degrees(Atan2(Cross(from, to), Dot(from, to)));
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
  return PseudoAngle({ 1.0, 0.0 }, CosSin(radians));
}

/// Unsigned angle in degrees, in [0, 180], between two directions.
inline double TurnAngle(Point2 from, Point2 to)
{
  return Degrees(Atan2(std::fabs(Cross(from, to)), Dot(from, to)));
}

} // namespace ags

#endif
