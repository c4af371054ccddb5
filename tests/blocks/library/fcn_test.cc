#include "blocks/math/fcn.h"

#include <gtest/gtest.h>

#include <cmath>

#include "blocks/math/demux.h"
#include "blocks/math/gain.h"
#include "blocks/math/integrator.h"
#include "blocks/math/mux.h"
#include "blocks/math/product.h"
#include "blocks/math/sum.h"
#include "blocks/sources/constant.h"
#include "core/block_harness.h"
#include "tests/blocks/block_test_util.h"
#include "tests/core/diagram_runner.h"

namespace blocksim {
namespace {

using testing::ExpectParameterError;
using testing::ExpectVectorNear;
using testing::Vec;

TEST(Fcn, ScalarInputsTimeAndConstants) {
  const Fcn f(FcnSettings{
      .expression = "k*x - v/2 + t, x*v", .inputs = "x v", .constants = "k", .values = {3}});
  ASSERT_EQ(f.num_inputs(), 2);
  ASSERT_EQ(f.output_port(0).width, 2);
  BlockHarness h(f);
  h.SetTime(0.5).SetInput("x", 2.0).SetInput("v", -4.0);
  // 3*2 - (-4)/2 + 0.5 = 8.5; 2 * -4 = -8.
  ExpectVectorNear(h.Output(0), Vec({8.5, -8}), 0);
}

TEST(Fcn, VectorInputElementsAreNumberedFromOne) {
  const Fcn lorenz(FcnSettings{.expression = "s*(x_2 - x_1), x_1*(r - x_3) - x_2, x_1*x_2 - b*x_3",
                               .inputs = "x",
                               .widths = {3},
                               .constants = "s r b",
                               .values = {10, 28, 8.0 / 3}});
  BlockHarness h(lorenz);
  h.SetInput("x", Vec({1, 2, 3}));
  // 10*(2-1) = 10; 1*(28-3) - 2 = 23; 1*2 - 8/3*3 = -6.
  ExpectVectorNear(h.Output(0), Vec({10, 23, 2 - 8.0 / 3 * 3}), 1e-15);
}

TEST(Fcn, FeedsThroughOnlyFromTheInputsItReads) {
  const Fcn f(FcnSettings{.expression = "2*a + t", .inputs = "a b"});
  EXPECT_TRUE(f.output_port(0).feedthrough.DependsOn(0));
  EXPECT_FALSE(f.output_port(0).feedthrough.DependsOn(1));
  // The checked harness sets b to NaN, which the output must not see.
  EXPECT_EQ(BlockHarness(f).SetChecked(true).SetTime(1).SetInput("a", 3.0).OutputValue(0), 7);
}

TEST(Fcn, WithoutInputsItIsASource) {
  const Fcn f(FcnSettings{.expression = "sin(t)", .inputs = ""});
  EXPECT_EQ(f.num_inputs(), 0);
  EXPECT_DOUBLE_EQ(BlockHarness(f).SetTime(0.25).OutputValue(0), std::sin(0.25));
}

TEST(Fcn, EachHarnessHasItsOwnVariables) {
  // Two evaluations of one block through two workspaces do not see each other's inputs.
  const Fcn f(FcnSettings{.expression = "u*u"});
  BlockHarness a(f);
  BlockHarness b(f);
  a.SetInput(0, 3.0);
  b.SetInput(0, 5.0);
  EXPECT_EQ(a.OutputValue(0), 9);
  EXPECT_EQ(b.OutputValue(0), 25);
  EXPECT_EQ(a.OutputValue(0), 9);
}

TEST(Fcn, RejectsBadExpressionsAndNames) {
  using S = FcnSettings;
  ExpectParameterError([] { Fcn(S{.expression = "2*"}); }, "expression", "cannot be used");
  ExpectParameterError([] { Fcn(S{.expression = "2*w"}); }, "expression", "w");
  ExpectParameterError([] { Fcn(S{.expression = "u", .inputs = "u u"}); }, "inputs",
                       "names 'u' twice");
  ExpectParameterError([] { Fcn(S{.expression = "t", .inputs = "t"}); }, "inputs", "'t'");
  ExpectParameterError([] { Fcn(S{.expression = "u", .constants = "u", .values = {1}}); },
                       "constants", "names 'u' twice");
  ExpectParameterError(
      [] {
        Fcn(S{.expression = "u", .widths = {1, 2}});
      },
      "widths", "needs 1 values (one per input), got 2");
  ExpectParameterError([] { Fcn(S{.expression = "u", .widths = {0}}); }, "widths", "at least 1");
  ExpectParameterError([] { Fcn(S{.expression = "k", .constants = "k"}); }, "values",
                       "needs 1 values (one per constant), got 0");
  ExpectParameterError([] { Fcn(S{.expression = "u", .inputs = "2x"}); }, "inputs",
                       "cannot be used");
}

constexpr double kMu = 1.5;

Diagram VanDerPolWithFcn() {
  Diagram d("vdp_fcn");
  d.Add<Fcn>("f", FcnSettings{.expression = "x_2, mu*((1 - x_1*x_1)*x_2) - x_1",
                              .inputs = "x",
                              .widths = {2},
                              .constants = "mu",
                              .values = {kMu}});
  d.Add<Integrator>("x", IntegratorSettings{.x0 = {2, 0}, .width = 2});
  d.Connect("f.y", "x.u");
  d.Connect("x.y", "f.x");
  return d;
}

// The same right-hand side from Product, Sum, Gain and Constant blocks, doing the same
// operations in the same order as the expression.
Diagram VanDerPolFromPrimitives() {
  Diagram d("vdp_primitives");
  d.Add<Integrator>("x", IntegratorSettings{.x0 = {2, 0}, .width = 2});
  d.Add<Demux>("split", DemuxSettings{.widths = {1, 1}});
  d.Add<Product>("square", ProductSettings{.ops = "**"});
  d.Add<Constant>("one", ConstantSettings{.value = {1}});
  d.Add<Sum>("one_minus", SumSettings{.signs = "+-"});
  d.Add<Product>("times_x2", ProductSettings{.ops = "**"});
  d.Add<Gain>("mu", GainSettings{.k = kMu});
  d.Add<Sum>("f2", SumSettings{.signs = "+-"});
  d.Add<Mux>("f", MuxSettings{.widths = {1, 1}});
  d.Connect("x.y", "split.u");
  d.Connect("split.y1", "square.u1");
  d.Connect("split.y1", "square.u2");
  d.Connect("one.y", "one_minus.u1");
  d.Connect("square.y", "one_minus.u2");
  d.Connect("one_minus.y", "times_x2.u1");
  d.Connect("split.y2", "times_x2.u2");
  d.Connect("times_x2.y", "mu.u");
  d.Connect("mu.y", "f2.u1");
  d.Connect("split.y1", "f2.u2");
  d.Connect("split.y2", "f.u1");
  d.Connect("f2.y", "f.u2");
  d.Connect("f.y", "x.u");
  return d;
}

class FcnVanDerPol : public ::testing::TestWithParam<std::string> {};

// x1' = x2, x2' = mu (1 - x1^2) x2 - x1 as one Fcn equals the primitive model to the last bit,
// with a fixed-step and an adaptive solver.
TEST_P(FcnVanDerPol, MatchesTheSameModelBuiltFromPrimitivesBitForBit) {
  SimulatorConfig config;
  config.solver = GetParam();
  config.stop = 20;
  config.step = 1e-3;
  const std::vector<LogRequest> logs = {{"x.y", -1, "x"}};
  const auto a = testing::RunDiagram(VanDerPolWithFcn(), config, logs);
  const auto b = testing::RunDiagram(VanDerPolFromPrimitives(), config, logs);
  ASSERT_EQ(a.log.rows(), b.log.rows());
  ASSERT_GT(a.log.rows(), 100u);
  for (size_t row = 0; row < a.log.rows(); ++row) {
    ASSERT_EQ(a.log.times()[row], b.log.times()[row]) << "row " << row;
    ASSERT_EQ(a.log.value(row, 0), b.log.value(row, 0)) << "row " << row;
    ASSERT_EQ(a.log.value(row, 1), b.log.value(row, 1)) << "row " << row;
  }
  // On the limit cycle |x1| peaks near 2 for every mu (2.02 at mu = 1.5).
  double largest = 0;
  for (size_t row = a.log.rows() / 2; row < a.log.rows(); ++row) {
    largest = std::max(largest, std::abs(a.log.value(row, 0)));
  }
  EXPECT_NEAR(largest, 2.0, 0.05);
}

INSTANTIATE_TEST_SUITE_P(Solvers, FcnVanDerPol, ::testing::Values("rk4", "dopri5"));

}  // namespace
}  // namespace blocksim
