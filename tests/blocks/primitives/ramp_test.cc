#include "blocks/sources/ramp.h"

#include <gtest/gtest.h>

#include <cmath>

#include "blocks/standard_blocks.h"
#include "core/block_harness.h"
#include "tests/blocks/block_test_util.h"

namespace blocksim {
namespace {

using testing::ExpectParameterError;

// Ramp starting at t = 1 with slope 2 from 0.5.
const RampSettings kRamp = {.start = 1, .slope = 2, .initial = 0.5};

TEST(Ramp, FlatBeforeTheStartSlopedFromIt) {
  const Ramp ramp(kRamp);
  BlockHarness h(ramp);
  EXPECT_EQ(h.SetTime(0).SetModesFromZeroCrossings().OutputValue(0), 0.5);  // g = -1
  EXPECT_EQ(h.SetTime(1).SetModesFromZeroCrossings().OutputValue(0), 0.5);  // g = 0, slope x 0
  EXPECT_EQ(h.SetTime(3).SetModesFromZeroCrossings().OutputValue(0), 4.5);  // 0.5 + 2 * 2
  EXPECT_EQ(h.SetTime(3).ZeroCrossings()[0], 2);                            // 3 - 1
}

TEST(Ramp, BranchFollowsTheHeldMode) {
  const Ramp ramp(kRamp);
  // A trial point past the start inside a step that began before it: still flat.
  EXPECT_EQ(BlockHarness(ramp).SetTime(1.5).SetMode(0, -1).OutputValue(0), 0.5);
  // After the located kink the sloped branch is continued (not clipped) at 1.5: 0.5 + 2 * 0.5.
  EXPECT_EQ(BlockHarness(ramp).SetTime(1.5).SetMode(0, 1).OutputValue(0), 1.5);
}

TEST(Ramp, NextTimeEventIsTheStart) {
  const Ramp ramp(kRamp);
  EXPECT_EQ(ramp.NextTimeEvent(0), 1);
  EXPECT_EQ(ramp.NextTimeEvent(1), kNever);
}

TEST(Ramp, FromParameters) {
  const auto ramp =
      StandardBlocks().Make("Ramp", {{"start", 2.0}, {"slope", -1.0}, {"initial", 1.0}});
  EXPECT_EQ(BlockHarness(*ramp).SetTime(5).SetModesFromZeroCrossings().OutputValue(0), -2);
}

TEST(Ramp, RejectsValuesThatAreNotFinite) {
  ExpectParameterError([] { Ramp(RampSettings{.start = NAN}); }, "start",
                       "must be finite, got nan");
  ExpectParameterError([] { Ramp(RampSettings{.slope = INFINITY}); }, "slope",
                       "must be finite, got inf");
  ExpectParameterError(
      [] {
        StandardBlocks().Make("Ramp", {{"initial", -INFINITY}});
      },
      "initial", "must be finite, got -inf");
}

}  // namespace
}  // namespace blocksim
