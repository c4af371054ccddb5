#include "blocks/nonlinear/sign.h"

#include <gtest/gtest.h>

#include "blocks/standard_blocks.h"
#include "core/block_harness.h"
#include "tests/blocks/block_test_util.h"

namespace blocksim {
namespace {

using testing::ExpectParameterError;
using testing::ExpectVectorNear;
using testing::Vec;

TEST(Sign, PositiveNegativeAndZero) {
  const Sign sign(SignSettings{});
  BlockHarness h(sign);
  EXPECT_EQ(h.SetInput(0, 3.0).SetModesFromZeroCrossings().OutputValue(0), 1);
  EXPECT_EQ(h.SetInput(0, -0.2).SetModesFromZeroCrossings().OutputValue(0), -1);
  EXPECT_EQ(h.SetInput(0, 0.0).SetModesFromZeroCrossings().OutputValue(0), 0);  // sgn(0) = 0
}

TEST(Sign, ZeroCrossingIsTheInput) {
  const Sign sign(SignSettings{.width = 3});
  ASSERT_EQ(sign.num_zero_crossings(), 3);
  BlockHarness h(sign);
  h.SetInput(0, Vec({3, -0.2, 0}));
  ExpectVectorNear(h.ZeroCrossings(), Vec({3, -0.2, 0}));
  ExpectVectorNear(h.SetModesFromZeroCrossings().Output(0), Vec({1, -1, 0}));
}

TEST(Sign, OutputIsTheHeldModeNotTheLiveSign) {
  // A trial point inside a step that started with u > 0 keeps +1 until the crossing is located.
  const Sign sign(SignSettings{});
  EXPECT_EQ(BlockHarness(sign).SetInput(0, -0.5).SetMode(0, 1).OutputValue(0), 1);
}

TEST(Sign, FromParametersAndBadWidth) {
  EXPECT_EQ(StandardBlocks().Make("Sign", {{"width", 2.0}})->output_port(0).width, 2);
  ExpectParameterError([] { Sign(SignSettings{.width = 0}); }, "width", "must be at least 1");
}

}  // namespace
}  // namespace blocksim
