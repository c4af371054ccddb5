#include "blocks/discrete/zero_order_hold.h"

#include <gtest/gtest.h>

#include <cmath>

#include "blocks/standard_blocks.h"
#include "core/block_harness.h"
#include "tests/blocks/block_test_util.h"

namespace blocksim {
namespace {

using testing::ExpectParameterError;
using testing::ExpectVectorNear;
using testing::Vec;

TEST(ZeroOrderHold, OutputIsTheHeldSampleUpdateTakesTheInput) {
  const ZeroOrderHold hold(ZeroOrderHoldSettings{.period = 0.1, .offset = 0.05, .width = 2});
  EXPECT_EQ(hold.sample_time().period, 0.1);
  EXPECT_EQ(hold.sample_time().offset, 0.05);
  EXPECT_FALSE(hold.output_port(0).feedthrough.DependsOn(0));
  ExpectVectorNear(hold.discrete_initial_state(), Vec({0, 0}));  // 0 before the first hit
  BlockHarness h(hold);
  h.SetInput(0, Vec({3, -4})).SetDiscreteState(Vec({1, 2}));
  ExpectVectorNear(h.Output(0), Vec({1, 2}));          // the held sample, not the input
  ExpectVectorNear(h.DiscreteUpdate(), Vec({3, -4}));  // the sample taken at a hit
}

TEST(ZeroOrderHold, FromParameters) {
  const auto hold =
      StandardBlocks().Make("ZeroOrderHold", {{"period", 0.25}, {"offset", 0.0}, {"width", 1.0}});
  EXPECT_EQ(hold->sample_time().period, 0.25);
  EXPECT_EQ(BlockHarness(*hold).SetInput(0, 7.0).DiscreteUpdate()[0], 7);
}

TEST(ZeroOrderHold, RejectsBadSampleTimesAndWidths) {
  using S = ZeroOrderHoldSettings;
  ExpectParameterError([] { ZeroOrderHold(S{.period = 0}); }, "period", "must be positive");
  ExpectParameterError([] { ZeroOrderHold(S{.period = -0.1}); }, "period", "must be positive");
  ExpectParameterError([] { ZeroOrderHold(S{.period = INFINITY}); }, "period", "finite");
  ExpectParameterError([] { ZeroOrderHold(S{.period = NAN}); }, "period", "got nan");
  ExpectParameterError([] { ZeroOrderHold(S{.offset = -0.01}); }, "offset", "must be non-negative");
  ExpectParameterError([] { ZeroOrderHold(S{.offset = INFINITY}); }, "offset", "finite");
  ExpectParameterError([] { ZeroOrderHold(S{.width = 0}); }, "width", "must be at least 1");
}

}  // namespace
}  // namespace blocksim
