// SPDX-License-Identifier: GPL-3.0-or-later
// The trigonometry of Geometry.h that answers without libm where it can (Atan2 on the
// axes, CosSin from what it remembers) gives, bit for bit, what std::atan2, std::cos and
// std::sin give.
#include "Geometry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iterator>
#include <limits>
#include <random>
#include <thread>
#include <vector>

namespace
{

bool SameBits(double a, double b)
{
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// Called through pointers, so that the compiler does not fuse them into one sincos call as
// it may inside CosSin: the reference is the two functions themselves.
double (*const Cosine)(double) = static_cast<double (*)(double)>(std::cos);
double (*const Sine)(double) = static_cast<double (*)(double)>(std::sin);

TEST(Geometry, Atan2IsStdAtan2ToTheBitOnTheAxesAndOffThem)
{
  const double infinity = std::numeric_limits<double>::infinity();
  const double denormal = std::numeric_limits<double>::denorm_min();
  std::vector<double> values{ 0.0, -0.0, 1.0, -1.0, 5.0, -7.5, 1e-300, -1e-300, denormal, -denormal,
    1e300, -1e300, infinity, -infinity };
  std::mt19937 random(5);
  std::uniform_real_distribution<double> any(-1e3, 1e3);
  for (int i = 0; i < 200; ++i)
  {
    values.push_back(any(random));
  }
  for (const double y : values)
  {
    for (const double x : values)
    {
      EXPECT_TRUE(SameBits(ags::Atan2(y, x), std::atan2(y, x))) << "y " << y << ", x " << x;
    }
  }
}

/// CosSin of every argument, asked in `order`, against std::cos and std::sin.
void ExpectCosSinOfEach(const std::vector<double>& order)
{
  for (const double radians : order)
  {
    const ags::Point2 cosSin = ags::CosSin(radians);
    EXPECT_TRUE(SameBits(cosSin.x, Cosine(radians))) << radians;
    EXPECT_TRUE(SameBits(cosSin.y, Sine(radians))) << radians;
  }
}

TEST(Geometry, CosSinIsStdCosAndSinToTheBitWhateverItRemembers)
{
  // A few angles that come back (a rectilinear face's), signed zeros among them, mixed with
  // many that do not: remembered ones are met again after others took their places.
  std::vector<double> order;
  std::mt19937 random(11);
  std::uniform_real_distribution<double> any(-10.0, 10.0);
  const double returning[] = { 0.0, -0.0, 0.5 * ags::Pi, ags::Pi, -0.5 * ags::Pi, 1.5 * ags::Pi,
    270.0 * ags::Pi / 180.0 };
  for (int i = 0; i < 5000; ++i)
  {
    order.push_back(i % 3 == 0 ? any(random) : returning[random() % std::size(returning)]);
  }
  ExpectCosSinOfEach(order);
  // Each thread remembers its own.
  std::vector<double> reversed(order.rbegin(), order.rend());
  std::thread other([&reversed] { ExpectCosSinOfEach(reversed); });
  ExpectCosSinOfEach(order);
  other.join();
}

TEST(Geometry, RotatedTurnsByTheAngle)
{
  const ags::Point2 turned = ags::Rotated({ 2.0, 0.0 }, 0.5 * ags::Pi);
  EXPECT_NEAR(turned.x, 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(turned.y, 2.0);
}

} // namespace
