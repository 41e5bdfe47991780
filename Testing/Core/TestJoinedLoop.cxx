// SPDX-License-Identifier: GPL-3.0-or-later
// The joined loop of a multiloop face (paper 5.5): the outer loop with a detour into every
// hole along a joining line, walked there and back.
#include "InputError.h"
#include "JoinedLoop.h"

#include <gtest/gtest.h>

#include <cstddef>
#include <vector>

namespace
{
using Ids = std::vector<std::size_t>;

TEST(JoinedLoop, OfASingleLoopIsThatLoopClosed)
{
  EXPECT_EQ(ags::JoinedLoop({ { 0, 1, 2, 3 } }, {}), (Ids{ 0, 1, 2, 3, 0 }));
}

TEST(JoinedLoop, WalksABridgeThereAndBack)
{
  // Outer 0-3, hole 4-7, the bridge 1-8-9-5 from the outer loop to the hole.
  const Ids joined = ags::JoinedLoop({ { 0, 1, 2, 3 }, { 4, 5, 6, 7 } }, { { 0, 1, { 1, 8, 9, 5 } } });
  EXPECT_EQ(joined, (Ids{ 0, 1, 8, 9, 5, 6, 7, 4, 5, 9, 8, 1, 2, 3, 0 }));
}

TEST(JoinedLoop, FollowsJoinsEitherWayAndChainsOfHoles)
{
  // Hole A (4-5) joined from the outer loop's node 2 by a line that starts on A; hole B
  // (6-7) joined to A only; hole C (8-9) joined at the outer loop's node 2 as well.
  const std::vector<Ids> loops{ { 0, 1, 2, 3 }, { 4, 5, 10 }, { 6, 7, 11 }, { 8, 9, 12 } };
  const std::vector<ags::LoopJoin> joins{ { 1, 0, { 4, 2 } }, { 1, 2, { 5, 6 } },
    { 0, 3, { 2, 13, 8 } } };
  const Ids joined = ags::JoinedLoop(loops, joins);
  EXPECT_EQ(joined,
    (Ids{ 0, 1, 2, 4, 5, 6, 7, 11, 6, 5, 10, 4, 2, 13, 8, 9, 12, 8, 13, 2, 3, 0 }));
}

TEST(JoinedLoop, RefusesAHoleThatNoLineJoins)
{
  EXPECT_THROW(ags::JoinedLoop({ { 0, 1, 2 }, { 3, 4, 5 } }, {}), ags::InputError);
  EXPECT_THROW(ags::JoinedLoop({ { 0, 1, 2 }, { 3, 4, 5 } }, { { 0, 1, { 0, 9 } } }), ags::InputError);
}

} // namespace
