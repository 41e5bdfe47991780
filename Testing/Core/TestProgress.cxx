// SPDX-License-Identifier: GPL-3.0-or-later
// Progress reporting, and stopping when the callback asks to.
#include "CoreTestShapes.h"

#include "InputError.h"
#include "Progress.h"

#include <gtest/gtest.h>

#include <vector>

namespace
{
using namespace agstest;

TEST(Progress, CallbackReturningFalseMakesMarkConcavityThrowAborted)
{
  const std::vector<ags::Face> faces = ags::BuildFaces(Loops(PlateWithSlots()), false);
  const ags::ProgressCallback stop = [](double) { return false; };
  EXPECT_THROW(ags::MarkConcavity(faces, WithElementSize(5.0), stop), ags::Aborted);
}

TEST(Progress, CallbackReturningFalseMakesBuildFacesThrowAborted)
{
  const ags::ProgressCallback stop = [](double) { return false; };
  EXPECT_THROW(ags::BuildFaces(Loops(PlateWithSlots()), false, stop), ags::Aborted);
}

TEST(Progress, MarkConcavityReportsNonDecreasingFractionsUpToOne)
{
  const std::vector<ags::Face> faces = ags::BuildFaces(Loops(PlateWithSlots()), false);
  std::vector<double> reported;
  const ags::ProgressCallback record = [&reported](double fraction) {
    reported.push_back(fraction);
    return true;
  };
  ags::MarkConcavity(faces, WithElementSize(5.0), record);
  ASSERT_FALSE(reported.empty());
  for (std::size_t i = 0; i < reported.size(); ++i)
  {
    EXPECT_GE(reported[i], 0.0);
    EXPECT_LE(reported[i], 1.0);
    if (i > 0)
    {
      EXPECT_GE(reported[i], reported[i - 1]);
    }
  }
  EXPECT_DOUBLE_EQ(reported.back(), 1.0);
}

} // namespace
