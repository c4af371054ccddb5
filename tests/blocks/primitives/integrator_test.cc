#include "blocks/math/integrator.h"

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

TEST(Integrator, DerivativeIsTheInputOutputIsTheState) {
  const Integrator integrator(IntegratorSettings{.x0 = {1, -2}, .width = 2});
  EXPECT_FALSE(integrator.output_port(0).feedthrough.DependsOn(0));
  ExpectVectorNear(integrator.continuous_initial_state(), Vec({1, -2}));
  BlockHarness h(integrator);
  h.SetInput(0, Vec({0.5, 3})).SetContinuousState(Vec({4, 5}));
  ExpectVectorNear(h.Derivatives(), Vec({0.5, 3}));
  ExpectVectorNear(h.Output(0), Vec({4, 5}));
}

TEST(Integrator, ScalarInitialValueFillsTheWidth) {
  const Integrator integrator(IntegratorSettings{.x0 = {2.5}, .width = 3});
  EXPECT_EQ(integrator.input_port(0).width, 3);
  ExpectVectorNear(integrator.continuous_initial_state(), Vec({2.5, 2.5, 2.5}));
}

TEST(Integrator, FromParameters) {
  const auto broadcast = StandardBlocks().Make("Integrator", {{"x0", 1.0}, {"width", 2.0}});
  ExpectVectorNear(broadcast->continuous_initial_state(), Vec({1, 1}));
  const auto each =
      StandardBlocks().Make("Integrator", {{"x0", std::vector<double>{1, 2, 3}}, {"width", 3.0}});
  ExpectVectorNear(each->continuous_initial_state(), Vec({1, 2, 3}));
}

TEST(Integrator, RejectsBadInitialValuesAndWidths) {
  using S = IntegratorSettings;
  ExpectParameterError(
      [] {
        Integrator(S{.x0 = {1, 2}, .width = 3});
      },
      "x0", "must have 1 element or 3");
  ExpectParameterError([] { Integrator(S{.x0 = {}}); }, "x0", "must have 1 element");
  ExpectParameterError([] { Integrator(S{.width = 0}); }, "width", "must be at least 1");
  ExpectParameterError([] { Integrator(S{.x0 = {NAN}}); }, "x0",
                       "must be finite in every element, got [nan]");
}

TEST(Integrator, RejectsBadResetsAndLimits) {
  using S = IntegratorSettings;
  ExpectParameterError([] { Integrator(S{.reset = "up"}); }, "reset", "must be one of");
  ExpectParameterError([] { Integrator(S{.reset_value = "input"}); }, "reset_value",
                       "needs a reset direction");
  ExpectParameterError([] { Integrator(S{.lower = 1, .upper = 1}); }, "lower",
                       "must be below upper, got lower = 1 and upper = 1");
  ExpectParameterError([] { Integrator(S{.x0 = {2}, .upper = 1}); }, "x0",
                       "must lie within [lower, upper] = [-inf, 1]");
}

TEST(Integrator, ResetAndLimitsDeclareTheirPortsAndCrossings) {
  const Integrator plain(IntegratorSettings{});
  EXPECT_EQ(plain.num_zero_crossings(), 0);
  EXPECT_FALSE(plain.has_state_reset());
  // Per element x - upper, x - lower and u, then the trigger.
  const Integrator both(IntegratorSettings{
      .width = 2, .reset = "either", .reset_value = "input", .lower = -1, .upper = 1});
  EXPECT_EQ(both.num_inputs(), 3);
  EXPECT_EQ(both.input_port(1).name, "reset");
  EXPECT_EQ(both.input_port(2).name, "xr");
  EXPECT_EQ(both.input_port(2).width, 2);
  EXPECT_EQ(both.num_zero_crossings(), 7);
  EXPECT_TRUE(both.has_state_reset());
  // The reset inputs are read at events only: no feedthrough, so y may feed xr.
  EXPECT_FALSE(both.output_port(0).feedthrough.DependsOn(2));
}

}  // namespace
}  // namespace blocksim
