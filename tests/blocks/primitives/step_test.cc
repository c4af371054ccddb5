#include "blocks/sources/step.h"

#include <gtest/gtest.h>

#include <cmath>

#include "blocks/standard_blocks.h"
#include "core/block_harness.h"
#include "tests/blocks/block_test_util.h"

namespace blocksim {
namespace {

using testing::ExpectParameterError;

// Step at T = 2 from -1 to 3.
const StepSettings kStep = {.time = 2, .before = -1, .after = 3};

TEST(Step, ZeroCrossingIsTimeMinusSwitchTime) {
  const Step step(kStep);
  ASSERT_EQ(step.num_zero_crossings(), 1);
  BlockHarness h(step);
  EXPECT_DOUBLE_EQ(h.SetTime(0.5).ZeroCrossings()[0], -1.5);  // 0.5 - 2
  EXPECT_DOUBLE_EQ(h.SetTime(2).ZeroCrossings()[0], 0);
  EXPECT_DOUBLE_EQ(h.SetTime(3.25).ZeroCrossings()[0], 1.25);
}

TEST(Step, LevelFollowsTheModeOfEachSign) {
  const Step step(kStep);
  BlockHarness h(step);
  // Before T: g = -1.5 < 0, mode -1 -> before.
  EXPECT_EQ(h.SetTime(0.5).SetModesFromZeroCrossings().OutputValue(0), -1);
  // At T: g = 0, mode 0 -> after; the step has happened at its own time.
  EXPECT_EQ(h.SetTime(2).SetModesFromZeroCrossings().OutputValue(0), 3);
  // After T: g = 1.25 > 0, mode +1 -> after.
  EXPECT_EQ(h.SetTime(3.25).SetModesFromZeroCrossings().OutputValue(0), 3);
}

TEST(Step, HoldsTheModeRatherThanTheLiveTime) {
  // Inside a major step that started before T, the engine holds mode -1 even at trial points past
  // T, until it locates the crossing; the output must not jump early.
  const Step step(kStep);
  EXPECT_EQ(BlockHarness(step).SetTime(2.5).SetMode(0, -1).OutputValue(0), -1);
}

TEST(Step, NextTimeEventIsTheSwitchUntilItHasPassed) {
  const Step step(kStep);
  EXPECT_EQ(step.NextTimeEvent(0), 2);
  EXPECT_EQ(step.NextTimeEvent(1.999), 2);
  EXPECT_EQ(step.NextTimeEvent(2), kNever);  // strictly after t
  EXPECT_EQ(step.NextTimeEvent(5), kNever);
}

TEST(Step, FromParameters) {
  const auto step = StandardBlocks().Make("Step", {{"time", 1.0}, {"before", 0.0}, {"after", 5.0}});
  BlockHarness h(*step);
  EXPECT_EQ(h.SetTime(0.99).SetModesFromZeroCrossings().OutputValue(0), 0);
  EXPECT_EQ(h.SetTime(1.01).SetModesFromZeroCrossings().OutputValue(0), 5);
}

TEST(Step, RejectsValuesThatAreNotFinite) {
  // A NaN switch time would never be reached (every comparison with it is false).
  ExpectParameterError([] { Step(StepSettings{.time = NAN}); }, "time", "must be finite, got nan");
  ExpectParameterError([] { Step(StepSettings{.before = INFINITY}); }, "before",
                       "must be finite, got inf");
  ExpectParameterError(
      [] {
        StandardBlocks().Make("Step", {{"after", NAN}});
      },
      "after", "must be finite, got nan");
}

}  // namespace
}  // namespace blocksim
