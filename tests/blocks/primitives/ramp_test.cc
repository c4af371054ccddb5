#include "blocks/sources/ramp.h"

#include <gtest/gtest.h>

#include "core/block_harness.h"

namespace blocksim {
namespace {

// Ramp starting at t = 1 with slope 2 from 0.5.
TEST(Ramp, FlatBeforeTheStartSlopedFromIt) {
  const Ramp ramp(1, 2, 0.5);
  BlockHarness h(ramp);
  EXPECT_EQ(h.SetTime(0).SetModesFromZeroCrossings().OutputValue(0), 0.5);  // g = -1
  EXPECT_EQ(h.SetTime(1).SetModesFromZeroCrossings().OutputValue(0), 0.5);  // g = 0, slope x 0
  EXPECT_EQ(h.SetTime(3).SetModesFromZeroCrossings().OutputValue(0), 4.5);  // 0.5 + 2 * 2
  EXPECT_EQ(h.SetTime(3).ZeroCrossings()[0], 2);                            // 3 - 1
}

TEST(Ramp, BranchFollowsTheHeldMode) {
  const Ramp ramp(1, 2, 0.5);
  // A trial point past the start inside a step that began before it: still flat.
  EXPECT_EQ(BlockHarness(ramp).SetTime(1.5).SetMode(0, -1).OutputValue(0), 0.5);
  // After the located kink the sloped branch is continued (not clipped) at 1.5: 0.5 + 2 * 0.5.
  EXPECT_EQ(BlockHarness(ramp).SetTime(1.5).SetMode(0, 1).OutputValue(0), 1.5);
}

TEST(Ramp, NextTimeEventIsTheStart) {
  const Ramp ramp(1, 2, 0.5);
  EXPECT_EQ(ramp.NextTimeEvent(0), 1);
  EXPECT_EQ(ramp.NextTimeEvent(1), kNever);
}

TEST(Ramp, FromParameters) {
  const Ramp ramp(Parameters{{"start", 2.0}, {"slope", -1.0}, {"initial", 1.0}});
  EXPECT_EQ(BlockHarness(ramp).SetTime(5).SetModesFromZeroCrossings().OutputValue(0), -2);
}

}  // namespace
}  // namespace blocksim
