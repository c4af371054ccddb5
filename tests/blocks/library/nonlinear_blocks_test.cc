// Switch, Relay, DeadZone, Quantizer, Compare, LogicalOperator, RateLimiter and Backlash, alone
// in the harness and in diagrams against closed forms, with a fixed-step and an adaptive solver.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "blocks/math/integrator.h"
#include "blocks/nonlinear/backlash.h"
#include "blocks/nonlinear/compare.h"
#include "blocks/nonlinear/dead_zone.h"
#include "blocks/nonlinear/logical_operator.h"
#include "blocks/nonlinear/quantizer.h"
#include "blocks/nonlinear/rate_limiter.h"
#include "blocks/nonlinear/relay.h"
#include "blocks/nonlinear/switch.h"
#include "blocks/sources/clock.h"
#include "blocks/sources/constant.h"
#include "blocks/sources/ramp.h"
#include "blocks/sources/sine.h"
#include "core/block_harness.h"
#include "tests/blocks/block_test_util.h"
#include "tests/blocks/library/run_util.h"

namespace blocksim {
namespace {

using testing::ExpectParameterError;

class NonlinearRun : public SolverTest {};
using testing::ExpectVectorNear;
using testing::Vec;

constexpr double kPi = std::numbers::pi;

TEST(Switch, PassesTheFirstInputWhileTheControlMeetsTheCriterion) {
  const Switch ge(SwitchSettings{.criterion = ">=", .threshold = 1});
  const Switch gt(SwitchSettings{.criterion = ">", .threshold = 1});
  const Switch ne(SwitchSettings{.criterion = "!=0"});
  auto pass = [](const Switch& s, double control) {
    return BlockHarness(s)
        .SetInput("u1", 10.0)
        .SetInput("u2", control)
        .SetInput("u3", 30.0)
        .SetModesFromZeroCrossings()
        .OutputValue(0);
  };
  EXPECT_EQ(pass(ge, 2), 10);
  EXPECT_EQ(pass(ge, 1), 10);  // on the threshold: >= holds
  EXPECT_EQ(pass(ge, 0), 30);
  EXPECT_EQ(pass(gt, 1), 30);  // > does not
  EXPECT_EQ(pass(gt, 1.5), 10);
  EXPECT_EQ(pass(ne, 0), 30);
  EXPECT_EQ(pass(ne, -2), 10);
  // The held mode, not the live control, picks the branch inside a step.
  EXPECT_EQ(BlockHarness(ge)
                .SetInput("u1", 10.0)
                .SetInput("u2", 5.0)
                .SetInput("u3", 30.0)
                .SetMode(0, -1)
                .OutputValue(0),
            30);
}

TEST_P(NonlinearRun, SwitchOnAClockSwitchesAtTheThresholdTime) {
  // y = 1 while t < 0.37, 3 after; its integral at t = 1 is 0.37 + 3 * 0.63 = 2.26, exact for
  // both solvers once a major step ends on the located crossing.
  Diagram d("switch");
  d.Add<Clock>("t", ClockSettings{});
  d.Add<Constant>("three", ConstantSettings{.value = {3}});
  d.Add<Constant>("one", ConstantSettings{.value = {1}});
  d.Add<Switch>("s", SwitchSettings{.criterion = ">=", .threshold = 0.37});
  d.Add<Integrator>("x", IntegratorSettings{});
  d.Connect("three.y", "s.u1");
  d.Connect("t.y", "s.u2");
  d.Connect("one.y", "s.u3");
  d.Connect("s.y", "x.u");
  const auto result = Run(std::move(d), 1, {{"x.y", -1, "x"}});
  EXPECT_NEAR(testing::FinalValue(result.log, "x"), 2.26, 1e-9);
  EXPECT_EQ(result.stats.events, 1);
}

TEST_P(NonlinearRun, RelaySwitchesOnASineAtTheHysteresisCrossings) {
  // u = sin t, on at u >= 0.5, off at u <= -0.5, starting off: on at pi/6, off at 7pi/6, on at
  // 13pi/6. The integral of y (1 on, 0 off) at t = 7 is (7pi/6 - pi/6) + (7 - 13pi/6).
  Diagram d("relay");
  d.Add<Sine>("u", SineSettings{});
  d.Add<Relay>("r", RelaySettings{.on_point = 0.5, .off_point = -0.5});
  d.Add<Integrator>("x", IntegratorSettings{});
  d.Connect("u.y", "r.u");
  d.Connect("r.y", "x.u");
  const auto result = Run(std::move(d), 7, {{"r.y", -1, "y"}, {"x.y", -1, "x"}});
  EXPECT_EQ(result.stats.events, 3);
  const std::vector<double> switches = SwitchTimes(result.log, "y");
  ASSERT_EQ(switches.size(), 3u);
  EXPECT_NEAR(switches[0], kPi / 6, 1e-9);
  EXPECT_NEAR(switches[1], 7 * kPi / 6, 1e-9);
  EXPECT_NEAR(switches[2], 13 * kPi / 6, 1e-9);
  EXPECT_NEAR(testing::FinalValue(result.log, "x"), kPi + 7 - 13 * kPi / 6, 1e-8);
}

TEST(Relay, KeepsItsSideBetweenTheThresholds) {
  const Relay relay(RelaySettings{.on_point = 1, .off_point = -1, .on_value = 5, .off_value = -5});
  BlockHarness h(relay);
  EXPECT_FALSE(h.SetInput(0, 0.0).AdvanceMajorStep());  // starts off in between
  EXPECT_EQ(h.OutputValue(0), -5);
  EXPECT_TRUE(h.SetInput(0, 1.0).AdvanceMajorStep());  // on at on_point
  EXPECT_FALSE(h.SetInput(0, -0.9).AdvanceMajorStep());
  EXPECT_EQ(h.OutputValue(0), 5);
  EXPECT_DOUBLE_EQ(h.ZeroCrossings()[0], 0.1);  // watching u - off_point now
  EXPECT_TRUE(h.SetInput(0, -1.0).AdvanceMajorStep());
  EXPECT_EQ(h.OutputValue(0), -5);
}

TEST(DeadZone, ZeroInsideTheExcessOutside) {
  const DeadZone zone(DeadZoneSettings{.lower = -1, .upper = 2});
  auto y = [&](double u) {
    return BlockHarness(zone).SetInput(0, u).SetModesFromZeroCrossings().OutputValue(0);
  };
  EXPECT_EQ(y(0.5), 0);
  EXPECT_EQ(y(2), 0);
  EXPECT_EQ(y(3.5), 1.5);
  EXPECT_EQ(y(-4), -3);
}

TEST(Quantizer, RoundsToTheQuantumAndHoldsTheLevelInsideAStep) {
  const Quantizer q(QuantizerSettings{.quantum = 0.5});
  BlockHarness h(q);
  EXPECT_EQ(h.SetInput(0, 0.74).OutputValue(0), 0.5);  // before any major step: live
  h.AdvanceMajorStep();
  EXPECT_EQ(h.SetInput(0, 0.76).OutputValue(0), 0.5);  // held until the located crossing
  ExpectVectorNear(h.ZeroCrossings(), Vec({0.76 - 0.75, 0.76 - 0.25}));
  EXPECT_TRUE(h.AdvanceMajorStep());
  EXPECT_EQ(h.OutputValue(0), 1);
  EXPECT_EQ(h.SetInput(0, -1.3).AdvanceMajorStep(), true);
  EXPECT_EQ(h.OutputValue(0), -1.5);
}

TEST_P(NonlinearRun, QuantizedRampIsAStaircase) {
  // u = t, q = 0.25: y = 0.25 round(4t); its integral over [0, 1] is
  // 0.25 * (0.125*0 + 0.25*(1 + 2 + 3) + 0.125*4) = 0.5.
  Diagram d("stairs");
  d.Add<Clock>("t", ClockSettings{});
  d.Add<Quantizer>("q", QuantizerSettings{.quantum = 0.25});
  d.Add<Integrator>("x", IntegratorSettings{});
  d.Connect("t.y", "q.u");
  d.Connect("q.y", "x.u");
  const auto result = Run(std::move(d), 1, {{"x.y", -1, "x"}});
  EXPECT_NEAR(testing::FinalValue(result.log, "x"), 0.5, 1e-9);
}

TEST(Compare, EveryRelationOnItsSide) {
  auto holds = [](const std::string& relation, double u) {
    const Compare c(CompareSettings{.relation = relation, .constant = 2});
    return BlockHarness(c).SetInput(0, u).SetModesFromZeroCrossings().OutputValue(0);
  };
  EXPECT_EQ(holds("==", 2), 1);
  EXPECT_EQ(holds("==", 2.5), 0);
  EXPECT_EQ(holds("!=", 2.5), 1);
  EXPECT_EQ(holds("<", 2), 0);
  EXPECT_EQ(holds("<=", 2), 1);
  EXPECT_EQ(holds(">", 3), 1);
  EXPECT_EQ(holds(">=", 1), 0);
}

TEST(Compare, EachWordIsItsSymbol) {
  auto output = [](const std::string& relation, double u) {
    const Compare c(CompareSettings{.relation = relation, .constant = 2});
    return BlockHarness(c).SetInput(0, u).SetModesFromZeroCrossings().OutputValue(0);
  };
  for (const auto& [word, symbol] : {std::pair{"eq", "=="},
                                     {"ne", "!="},
                                     {"lt", "<"},
                                     {"le", "<="},
                                     {"gt", ">"},
                                     {"ge", ">="}}) {
    for (double u : {1.0, 2.0, 3.0}) {
      EXPECT_EQ(output(word, u), output(symbol, u)) << word << " at u = " << u;
    }
  }
}

TEST(LogicalOperator, TruthTables) {
  auto logic = [](const std::string& op, std::initializer_list<double> inputs) {
    const LogicalOperator block(
        LogicalOperatorSettings{.op = op, .inputs = static_cast<int>(inputs.size())});
    BlockHarness h(block);
    int port = 0;
    for (double u : inputs) h.SetInput(port++, u);
    return h.OutputValue(0);
  };
  EXPECT_EQ(logic("AND", {1, 2, -3}), 1);
  EXPECT_EQ(logic("AND", {1, 0, 1}), 0);
  EXPECT_EQ(logic("OR", {0, 0, 0.5}), 1);
  EXPECT_EQ(logic("NOR", {0, 0}), 1);
  EXPECT_EQ(logic("NAND", {1, 1}), 0);
  EXPECT_EQ(logic("XOR", {1, 1, 1}), 1);
  EXPECT_EQ(logic("XOR", {1, 0, 1}), 0);
  EXPECT_EQ(logic("NOT", {0}), 1);
  EXPECT_EQ(logic("NOT", {3}), 0);
}

TEST_P(NonlinearRun, RateLimiterHoldsAFastRampToTheRisingRate) {
  // u = 5 (t - 0.2) from t = 0.2 through a limiter rising at 2/s: y = 2 (t - 0.2), u falling
  // ever further ahead. Its integral at t = 1 is 0.8^2 = 0.64.
  Diagram d("limited");
  d.Add<Ramp>("u", RampSettings{.start = 0.2, .slope = 5});
  d.Add<RateLimiter>("r", RateLimiterSettings{.rising = 2, .falling = -2});
  d.Add<Integrator>("x", IntegratorSettings{});
  d.Connect("u.y", "r.u");
  d.Connect("r.y", "x.u");
  const auto result = Run(std::move(d), 1, {{"r.y", -1, "y"}, {"x.y", -1, "x"}});
  for (size_t row = 0; row < result.log.rows(); ++row) {
    const double t = result.log.times()[row];
    EXPECT_NEAR(result.log.value(row, 0), 2 * std::max(0.0, t - 0.2), 1e-12) << t;
  }
  EXPECT_NEAR(testing::FinalValue(result.log, "x"), 0.64, 1e-12);
}

TEST(RateLimiter, FollowsAnInputThatMovesSlowerThanTheLimits) {
  const RateLimiter limiter(RateLimiterSettings{.rising = 2, .falling = -1});
  BlockHarness h(limiter);
  h.SetTime(0).SetInput(0, 1.0).AdvanceMajorStep();                // starts at u
  EXPECT_EQ(h.SetTime(0.5).SetInput(0, 1.5).OutputValue(0), 1.5);  // rate 1 < 2: followed
  EXPECT_EQ(h.SetInput(0, 3.0).OutputValue(0), 2);                 // rate 4: 1 + 2 * 0.5
  EXPECT_EQ(h.SetInput(0, -5.0).OutputValue(0), 0.5);              // rate -12: 1 - 1 * 0.5
}

TEST_P(NonlinearRun, BacklashOnASineHoldsAtThePeakUntilThePlayIsTakenUp) {
  // u = sin t, play 0.5, y(0) = 0: y = u - 0.25 from t = asin(0.25) to the peak pi/2, where y
  // stops at 0.75; it moves again once u + 0.25 = 0.75, at t = 5pi/6, and follows u + 0.25.
  Diagram d("backlash");
  d.Add<Sine>("u", SineSettings{});
  d.Add<Backlash>("b", BacklashSettings{.deadband = 0.5});
  d.Connect("u.y", "b.u");
  const auto result = Run(std::move(d), 4, {{"b.y", -1, "y"}});
  for (size_t row = 0; row < result.log.rows(); ++row) {
    const double t = result.log.times()[row];
    const double expected = t < std::asin(0.25) ? 0
                            : t < kPi / 2       ? std::sin(t) - 0.25
                            : t < 5 * kPi / 6   ? 0.75
                                                : std::sin(t) + 0.25;
    // Off by at most the input's travel over the step past the peak: h^2/2 for h <= 0.01.
    EXPECT_NEAR(result.log.value(row, 0), expected, 5e-5) << t;
  }
}

INSTANTIATE_TEST_SUITE_P(Solvers, NonlinearRun, ::testing::Values("rk4", "dopri5"));

TEST(NonlinearBlocks, RejectBadParameters) {
  ExpectParameterError([] { Switch(SwitchSettings{.criterion = "<"}); }, "criterion",
                       "must be one of");
  ExpectParameterError([] { Relay(RelaySettings{.on_point = 0, .off_point = 1}); }, "off_point",
                       "must be at most on_point");
  ExpectParameterError([] { DeadZone(DeadZoneSettings{.lower = 1, .upper = 1}); }, "lower",
                       "must be below upper");
  ExpectParameterError([] { Quantizer(QuantizerSettings{.quantum = 0}); }, "quantum",
                       "must be positive");
  ExpectParameterError([] { Compare(CompareSettings{.relation = "=>"}); }, "relation",
                       "must be one of");
  ExpectParameterError([] { LogicalOperator(LogicalOperatorSettings{.op = "NOT", .inputs = 2}); },
                       "inputs", "must be 1 for NOT");
  ExpectParameterError([] { LogicalOperator(LogicalOperatorSettings{.op = "AND", .inputs = 1}); },
                       "inputs", "must be at least 2 for AND");
  ExpectParameterError([] { RateLimiter(RateLimiterSettings{.falling = 1}); }, "falling",
                       "must be negative");
  ExpectParameterError([] { RateLimiter(RateLimiterSettings{.rising = 0}); }, "rising",
                       "must be positive");
  ExpectParameterError([] { Backlash(BacklashSettings{.deadband = -1}); }, "deadband",
                       "must be non-negative");
}

}  // namespace
}  // namespace blocksim
