#include "blocks/discrete/zero_order_hold.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/block_harness.h"
#include "tests/blocks/block_test_util.h"

namespace blocksim {
namespace {

using testing::ExpectParameterError;
using testing::ExpectVectorNear;
using testing::Vec;

TEST(ZeroOrderHold, OutputIsTheHeldSampleUpdateTakesTheInput) {
  const ZeroOrderHold hold(0.1, 0.05, 2);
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
  const ZeroOrderHold hold(Parameters{{"period", 0.25}, {"offset", 0.0}, {"width", 1.0}});
  EXPECT_EQ(hold.sample_time().period, 0.25);
  EXPECT_EQ(BlockHarness(hold).SetInput(0, 7.0).DiscreteUpdate()[0], 7);
}

TEST(ZeroOrderHold, RejectsBadSampleTimesAndWidths) {
  ExpectParameterError([] { ZeroOrderHold(0); }, "period", "must be positive");
  ExpectParameterError([] { ZeroOrderHold(-0.1); }, "period", "must be positive");
  ExpectParameterError([] { ZeroOrderHold{INFINITY}; }, "period", "finite");
  ExpectParameterError([] { ZeroOrderHold(0.1, -0.01); }, "offset", "must be non-negative");
  ExpectParameterError([] { ZeroOrderHold(0.1, 0, 0); }, "width", "must be at least 1");
}

}  // namespace
}  // namespace blocksim
