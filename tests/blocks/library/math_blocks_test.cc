// Math, Abs and MinMax against hand-computed values, and their switches on held modes.

#include <gtest/gtest.h>

#include <cmath>

#include "blocks/math/abs.h"
#include "blocks/math/integrator.h"
#include "blocks/math/math_function.h"
#include "blocks/math/min_max.h"
#include "blocks/sources/sine.h"
#include "core/block_harness.h"
#include "tests/blocks/block_test_util.h"
#include "tests/blocks/library/run_util.h"

namespace blocksim {
namespace {

using testing::ExpectParameterError;
using testing::ExpectVectorNear;
using testing::Vec;

class MathRun : public SolverTest {};

double Apply(const std::string& function, double u, double v = 0) {
  const MathFunction f(MathSettings{.function = function});
  BlockHarness h(f);
  h.SetInput("u", u);
  if (f.num_inputs() == 2) h.SetInput("v", v);
  return h.SetModesFromZeroCrossings().OutputValue(0);
}

TEST(Math, EveryFunction) {
  EXPECT_EQ(Apply("abs", -2.5), 2.5);
  EXPECT_EQ(Apply("sqrt", 6.25), 2.5);
  EXPECT_EQ(Apply("exp", 0), 1);
  EXPECT_EQ(Apply("log", 1), 0);
  EXPECT_DOUBLE_EQ(Apply("sin", 0.5), std::sin(0.5));
  EXPECT_DOUBLE_EQ(Apply("cos", 0.5), std::cos(0.5));
  EXPECT_DOUBLE_EQ(Apply("tanh", 0.5), std::tanh(0.5));
  EXPECT_EQ(Apply("sign", -0.1), -1);
  EXPECT_EQ(Apply("sign", 0), 0);
  EXPECT_EQ(Apply("pow", 2, 10), 1024);
  EXPECT_EQ(Apply("min", 2, -3), -3);
  EXPECT_EQ(Apply("max", 2, -3), 2);
}

TEST(Math, SwitchingFunctionsDeclareCrossingsAndFollowTheirModes) {
  EXPECT_EQ(MathFunction(MathSettings{.function = "sqrt", .width = 3}).num_zero_crossings(), 0);
  const MathFunction max(MathSettings{.function = "max", .width = 2});
  ASSERT_EQ(max.num_zero_crossings(), 2);
  BlockHarness h(max);
  h.SetInput("u", Vec({1, 5})).SetInput("v", Vec({2, 4}));
  ExpectVectorNear(h.ZeroCrossings(), Vec({-1, 1}));
  ExpectVectorNear(h.SetModesFromZeroCrossings().Output(0), Vec({2, 5}));
  // Inside a step the held side picks the branch: u stays selected past the crossing.
  ExpectVectorNear(h.SetInput("u", Vec({1, 3})).Output(0), Vec({2, 3}));
}

TEST(Abs, KinkIsAZeroCrossing) {
  const Abs abs(AbsSettings{.width = 2});
  BlockHarness h(abs);
  h.SetInput(0, Vec({-3, 4}));
  ExpectVectorNear(h.ZeroCrossings(), Vec({-3, 4}));
  ExpectVectorNear(h.SetModesFromZeroCrossings().Output(0), Vec({3, 4}));
}

TEST_P(MathRun, AbsOfASineIntegratesToFour) {
  // The integral of |sin t| over [0, 2 pi] is 4; the kink at pi is located.
  Diagram d("abs");
  d.Add<Sine>("u", SineSettings{});
  d.Add<Abs>("a", AbsSettings{});
  d.Add<Integrator>("x", IntegratorSettings{});
  d.Connect("u.y", "a.u");
  d.Connect("a.y", "x.u");
  const auto result = Run(std::move(d), 2 * std::numbers::pi, {{"x.y", -1, "x"}});
  EXPECT_NEAR(testing::FinalValue(result.log, "x"), 4, 1e-9);
  EXPECT_GE(result.stats.events, 1);
}

TEST(MinMax, OverInputsAndOverTheElementsOfOne) {
  const MinMax over_inputs(MinMaxSettings{.function = "min", .inputs = 3, .width = 2});
  BlockHarness h(over_inputs);
  h.SetInput("u1", Vec({1, 6})).SetInput("u2", Vec({-2, 7})).SetInput("u3", Vec({0, 5}));
  ExpectVectorNear(h.SetModesFromZeroCrossings().Output(0), Vec({-2, 5}));
  EXPECT_EQ(over_inputs.num_zero_crossings(), 6);  // 3 pairs per element

  const MinMax over_elements(MinMaxSettings{.function = "max", .inputs = 1, .width = 4});
  EXPECT_EQ(over_elements.output_port(0).width, 1);
  BlockHarness g(over_elements);
  g.SetInput("u1", Vec({3, 9, -1, 9}));
  EXPECT_EQ(g.SetModesFromZeroCrossings().OutputValue(0), 9);
}

INSTANTIATE_TEST_SUITE_P(Solvers, MathRun, ::testing::Values("rk4", "dopri5"));

TEST(MathBlocks, RejectBadParameters) {
  ExpectParameterError([] { MathFunction(MathSettings{.function = "erf"}); }, "function",
                       "must be one of");
  ExpectParameterError([] { Abs(AbsSettings{.width = 0}); }, "width", "must be at least 1");
  ExpectParameterError([] { MinMax(MinMaxSettings{.function = "mid"}); }, "function",
                       "must be one of");
  ExpectParameterError([] { MinMax(MinMaxSettings{.inputs = 0}); }, "inputs", "at least 1");
}

}  // namespace
}  // namespace blocksim
