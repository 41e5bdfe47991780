// SPDX-License-Identifier: GPL-3.0-or-later
// Points read with a recorded face frame (FrameReading.h): the frame BuildFaces finds, which
// stage 1 records, reads the face's points back to its own 2D coordinates; points moved off
// its plane, non-finite ones and duplicates are refused with a message naming the loop.
#include "Faces.h"
#include "FrameReading.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace
{

using ags::Point2;
using ags::Vec3;

/// An L of 60 x 40, its points turned out of the xy-plane by `turn` about (1, 2, 0.5)'s
/// direction (Rodrigues), moved to `at`.
std::vector<Vec3> TiltedL(double turn, Vec3 at)
{
  const std::vector<Point2> outline{ { 0, 0 }, { 60, 0 }, { 60, 20 }, { 30, 20 }, { 30, 40 }, { 0, 40 } };
  const Vec3 axis = (1.0 / std::sqrt(5.25)) * Vec3{ 1, 2, 0.5 };
  std::vector<Vec3> points;
  for (const Point2 p : outline)
  {
    const Vec3 q{ p.x, p.y, 0 };
    points.push_back(at + std::cos(turn) * q + std::sin(turn) * ags::Cross(axis, q) +
      (1.0 - std::cos(turn)) * ags::Dot(axis, q) * axis);
  }
  return points;
}

std::string MessageOf(const std::function<void()>& run)
{
  try
  {
    run();
  }
  catch (const ags::InputError& error)
  {
    return error.what();
  }
  return "";
}

TEST(FrameReading, AFacesOwnFrameReadsItsPointsBackToItsCoordinates)
{
  ags::InputLoop loop;
  loop.points = TiltedL(0.7, { 1e4, -3e3, 2e3 });
  const std::vector<ags::Face> faces = ags::BuildFaces({ loop }, false);
  ASSERT_EQ(faces.size(), 1u);
  ags::PlaneReader read(faces[0].frame);
  for (std::size_t i = 0; i < loop.points.size(); ++i)
  {
    const Point2 q = read(loop.points[i]);
    EXPECT_NEAR(q.x, faces[0].loops[0].points[i].x, 1e-9);
    EXPECT_NEAR(q.y, faces[0].loops[0].points[i].y, 1e-9);
  }
  EXPECT_NO_THROW(read.Check("loop 0 of face 0", "the record"));
}

TEST(FrameReading, PointsOffThePlaneAreRefusedAndTheMessageNamesTheLoopAndTheRecord)
{
  ags::InputLoop loop;
  loop.points = TiltedL(0.7, { 0, 0, 0 });
  const ags::PlaneFrame frame = ags::FrameOfLoop(loop);
  // 1e-4 of the L's extent (72) off the plane: more than the 1e-5 a recorded plane allows.
  ags::PlaneReader first(frame);
  ags::PlaneReader second(frame);
  for (std::size_t i = 0; i < loop.points.size(); ++i)
  {
    const double lift = i == 4 ? 7.2e-3 : 0.0;
    (i < 3 ? first : second)(loop.points[i] + lift * frame.normal);
  }
  EXPECT_NO_THROW(first.Check("loop 3 of face 1", "the record"));
  first.Merge(second);
  const std::string message = MessageOf([&] { first.Check("loop 3 of face 1", "the record"); });
  EXPECT_NE(message.find("loop 3 of face 1 lies off the plane of its frame in the record"), std::string::npos)
    << message;
  // Within the tolerance stage 1 allows a loop (1e-6 of its extent) is in the plane.
  ags::PlaneReader close(frame);
  for (const Vec3& p : loop.points)
  {
    close(p + 7.2e-5 * frame.normal);
  }
  EXPECT_NO_THROW(close.Check("loop 0 of face 0", "the record"));
}

TEST(FrameReading, APointThatIsNotFiniteIsRefused)
{
  ags::PlaneReader read(ags::PlaneFrame{});
  read({ 1, 2, 0 });
  read({ NAN, 2, 0 });
  const std::string message = MessageOf([&] { read.Check("face 2", "the record"); });
  EXPECT_EQ(message, "face 2 has a point with a non-finite coordinate");
}

TEST(FrameReading, DuplicateConsecutivePointsAreRefusedAsBuildFacesRefusesThem)
{
  const std::vector<Point2> square{ { 0, 0 }, { 10, 0 }, { 10, 10 }, { 0, 10 } };
  EXPECT_NO_THROW(ags::CheckNoDuplicatePoints("loop 0 of face 0", square, {}));
  std::vector<Point2> repeated = square;
  repeated.insert(repeated.begin() + 2, { 10, 1e-12 });
  const std::string message = MessageOf([&] { ags::CheckNoDuplicatePoints("loop 0 of face 0", repeated, {}); });
  EXPECT_NE(message.find("loop 0 of face 0 has duplicate consecutive points 1 and 2"), std::string::npos) << message;
  // The closing segment counts too.
  std::vector<Point2> closing = square;
  closing.push_back({ 0, 0 });
  const std::string last = MessageOf([&] { ags::CheckNoDuplicatePoints("loop 0 of face 0", closing, {}); });
  EXPECT_NE(last.find("duplicate consecutive points 4 and 0"), std::string::npos) << last;
}

TEST(FrameReading, AFaceInAnAxisAlignedPlaneAwayFromTheOriginGetsTheWorldAxesExactly)
{
  // 10^4 points at x = 3.1 in a zigzag: their centroid (rounded) is not at x = 3.1, which
  // turned the Newell normal by 1e-29 and moved the origin by an ulp.
  ags::InputLoop loop;
  for (int i = 0; i < 5000; ++i)
  {
    loop.points.push_back({ 3.1, 0.7 * i, i % 2 == 0 ? 0.0 : 0.3 });
  }
  for (int i = 4999; i >= 0; --i)
  {
    loop.points.push_back({ 3.1, 0.7 * i, i % 2 == 0 ? 2.0 : 2.3 });
  }
  const ags::PlaneFrame frame = ags::FrameOfLoop(loop);
  const Vec3 normal = frame.normal;
  EXPECT_TRUE(normal.x == 1.0 || normal.x == -1.0) << normal.x;
  EXPECT_EQ(normal.y, 0.0);
  EXPECT_EQ(normal.z, 0.0);
  EXPECT_EQ(frame.origin.x, 3.1);
  for (const Vec3& p : loop.points)
  {
    const Vec3 back = frame.ToSpace(frame.ToPlane(p));
    ASSERT_EQ(back.x, p.x);
    ASSERT_EQ(back.y, p.y);
    ASSERT_EQ(back.z, p.z);
  }
}

} // namespace
