#include "blocks/math/integrator.h"

#include <gtest/gtest.h>

#include "core/block_harness.h"
#include "tests/blocks/block_test_util.h"

namespace blocksim {
namespace {

using testing::ExpectParameterError;
using testing::ExpectVectorNear;
using testing::Vec;

TEST(Integrator, DerivativeIsTheInputOutputIsTheState) {
  const Integrator integrator(Vec({1, -2}));
  EXPECT_FALSE(integrator.output_port(0).feedthrough.DependsOn(0));
  ExpectVectorNear(integrator.continuous_initial_state(), Vec({1, -2}));
  BlockHarness h(integrator);
  h.SetInput(0, Vec({0.5, 3})).SetContinuousState(Vec({4, 5}));
  ExpectVectorNear(h.Derivatives(), Vec({0.5, 3}));
  ExpectVectorNear(h.Output(0), Vec({4, 5}));
}

TEST(Integrator, ScalarInitialValueFillsTheWidth) {
  const Integrator integrator(2.5, 3);
  EXPECT_EQ(integrator.input_port(0).width, 3);
  ExpectVectorNear(integrator.continuous_initial_state(), Vec({2.5, 2.5, 2.5}));
}

TEST(Integrator, FromParameters) {
  const Integrator broadcast(Parameters{{"x0", 1.0}, {"width", 2.0}});
  ExpectVectorNear(broadcast.continuous_initial_state(), Vec({1, 1}));
  const Integrator each(Parameters{{"x0", std::vector<double>{1, 2, 3}}, {"width", 3.0}});
  ExpectVectorNear(each.continuous_initial_state(), Vec({1, 2, 3}));
}

TEST(Integrator, RejectsBadInitialValuesAndWidths) {
  ExpectParameterError(
      [] {
        Integrator(Parameters{{"x0", std::vector<double>{1, 2}}, {"width", 3.0}});
      },
      "x0", "must have 1 element or 3");
  ExpectParameterError([] { Integrator{Eigen::VectorXd()}; }, "x0", "at least one element");
  ExpectParameterError([] { Integrator(0.0, 0); }, "width", "must be at least 1");
}

}  // namespace
}  // namespace blocksim
