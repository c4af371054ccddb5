// The continuous PID against closed forms: open loop (every gain and weight at once), in a loop
// with a first-order plant, and the time each anti-windup takes to leave saturation.

#include "blocks/math/pid.h"

#include <gtest/gtest.h>

#include <cmath>

#include "blocks/math/transfer_function.h"
#include "blocks/sources/constant.h"
#include "blocks/sources/ramp.h"
#include "blocks/sources/step.h"
#include "core/block_harness.h"
#include "tests/blocks/block_test_util.h"
#include "tests/core/diagram_runner.h"

namespace blocksim {
namespace {

using testing::RunDiagram;

class PidDiagram : public ::testing::TestWithParam<std::string> {
 protected:
  SimulatorConfig Settings(double stop, double output_step) const {
    SimulatorConfig config;
    config.solver = GetParam();
    config.stop = stop;
    config.step = 1e-3;
    config.rtol = 1e-10;
    config.atol = 1e-12;
    config.output_step = output_step;
    return config;
  }
};

TEST_P(PidDiagram, OpenLoopIsTheSumOfItsTerms) {
  // r = 1, y = t (c = 0.5, b = 0.8), ideal form P = 2, I = 3, D = 0.1, N = 20:
  //   P part  2 (0.8 - t)
  //   I part  2 * 3 * int_0^t (1 - s) ds = 6 (t - t^2 / 2)
  //   D part  2 * 0.1 * N s / (s + N) applied to e_d = 0.5 - t: the step 0.5 at t = 0 gives
  //           0.5 N e^(-N t), the ramp -t gives -(1 - e^(-N t)); times 0.2.
  Diagram d("open");
  d.Add<Constant>("r", ConstantSettings{.value = {1}});
  d.Add<Ramp>("y", RampSettings{});
  d.Add<Pid>("pid",
             PidSettings{.form = "ideal", .P = 2, .I = 3, .D = 0.1, .N = 20, .b = 0.8, .c = 0.5});
  d.Connect("r.y", "pid.r");
  d.Connect("y.y", "pid.y");
  const auto result = RunDiagram(std::move(d), Settings(1, 0.01), {{"pid.u", -1, "u"}});
  for (size_t row = 0; row < result.log.rows(); ++row) {
    const double t = result.log.times()[row];
    const double expected = 2 * (0.8 - t) + 6 * (t - t * t / 2) +
                            0.2 * (0.5 * 20 * std::exp(-20 * t) - (1 - std::exp(-20 * t)));
    EXPECT_NEAR(result.log.value(row, 0), expected, 1e-6) << "t = " << t;
  }
}

TEST_P(PidDiagram, PiOnAFirstOrderPlantIsTheClosedLoopTransferFunction) {
  // Plant G = 1 / (s + 1), PI C = 2 + 2 / s = 2 (s + 1) / s: the zero cancels the plant's pole,
  // the loop is L = 2 / s and the closed loop Y / R = 2 / (s + 2). For a unit step:
  //   y = 1 - e^(-2t),   e = e^(-2t),   u = 2 e + 2 int e = 2 e^(-2t) + 1 - e^(-2t) = 1 + e^(-2t).
  Diagram d("loop");
  d.Add<Step>("r", StepSettings{.time = 0, .before = 0, .after = 1});
  d.Add<Pid>("pid", PidSettings{.P = 2, .I = 2});
  d.Add<TransferFunction>("plant",
                          TransferFunctionSettings{.numerator = {1}, .denominator = {1, 1}});
  d.Connect("r.y", "pid.r");
  d.Connect("plant.y", "pid.y");
  d.Connect("pid.u", "plant.u");
  const auto result =
      RunDiagram(std::move(d), Settings(3, 0.01), {{"plant.y", -1, "y"}, {"pid.u", -1, "u"}});
  for (size_t row = 0; row < result.log.rows(); ++row) {
    const double t = result.log.times()[row];
    EXPECT_NEAR(result.log.value(row, 0), 1 - std::exp(-2 * t), 1e-6) << "t = " << t;
    EXPECT_NEAR(result.log.value(row, 1), 1 + std::exp(-2 * t), 1e-6) << "t = " << t;
  }
}

// PI with P = 0.5, I = 1, upper limit 1, on e = 1 until t = 2 and e = -1 after (r steps from 1
// to -1, y = 0). v = 0.5 e + x_i reaches the limit at t_s = 0.5 (x_i = t until then).
double TimeToLeaveSaturation(const std::string& solver, const std::string& anti_windup) {
  Diagram d("windup");
  d.Add<Step>("r", StepSettings{.time = 2, .before = 1, .after = -1});
  d.Add<Constant>("y", ConstantSettings{.value = {0}});
  d.Add<Pid>("pid",
             PidSettings{.P = 0.5, .I = 1, .upper = 1, .anti_windup = anti_windup, .Kb = 0.25});
  d.Connect("r.y", "pid.r");
  d.Connect("y.y", "pid.y");
  SimulatorConfig config;
  config.solver = solver;
  config.stop = 4;
  config.step = 1e-3;
  config.output_step = 1e-4;
  const auto result = RunDiagram(std::move(d), config, {{"pid.u", -1, "u"}});
  for (size_t row = 0; row < result.log.rows(); ++row) {
    if (result.log.times()[row] > 2 && result.log.value(row, 0) < 1 - 1e-9) {
      return result.log.times()[row];
    }
  }
  return NAN;
}

TEST_P(PidDiagram, AntiWindupLeavesSaturationWhenTheHandComputationSays) {
  // none: x_i = t, so at t > 2 v = -0.5 + 2 - (t - 2) falls below 1 at t = 2.5.
  EXPECT_NEAR(TimeToLeaveSaturation(GetParam(), "none"), 2.5, 2e-4);
  // clamping: x_i stops at 0.5 when v reaches 1 at t = 0.5; at t = 2 v = -0.5 + 0.5 = 0.
  EXPECT_NEAR(TimeToLeaveSaturation(GetParam(), "clamping"), 2, 2e-4);
  // back-calculation, Kb = 0.25: saturated, x_i' = e + 0.25 (1 - 0.5 e - x_i).
  //   t in [0.5, 2]: x_i = 4.5 - 4 e^(-0.25 (t - 0.5)), so x_i(2) = 4.5 - 4 e^(-0.375);
  //   t > 2 (e = -1): x_i = -2.5 + (x_i(2) + 2.5) e^(-0.25 (t - 2)) until v = x_i - 0.5 = 1:
  //   t = 2 + 4 ln((x_i(2) + 2.5) / 4) = 2.24330.
  const double x_i2 = 4.5 - 4 * std::exp(-0.375);
  EXPECT_NEAR(TimeToLeaveSaturation(GetParam(), "back-calculation"),
              2 + 4 * std::log((x_i2 + 2.5) / 4), 2e-4);
}

// A PID on constant r and y = 0, its reset input stepping from -1 to 1 at t = 1.
testing::RunResult RunWithReset(const SimulatorConfig& config, const PidSettings& pid, double r) {
  Diagram d("reset");
  d.Add<Constant>("r", ConstantSettings{.value = {r}});
  d.Add<Constant>("y", ConstantSettings{.value = {0}});
  d.Add<Step>("trigger", StepSettings{.time = 1, .before = -1, .after = 1});
  d.Add<Pid>("pid", pid);
  d.Connect("r.y", "pid.r");
  d.Connect("y.y", "pid.y");
  d.Connect("trigger.y", "pid.reset");
  return RunDiagram(std::move(d), config, {{"pid.u", -1, "u"}});
}

TEST_P(PidDiagram, AResetRestartsTheIntegralFromZero) {
  // PI, P = 2, I = 3, on the constant error e = 1: x_i = 3t, u = 2 + 3t. The trigger rises
  // through zero at t = 1, so x_i returns to 0 and u jumps from 2 + 3 = 5 to 2 there (by
  // -Ki e t_r = -3); after it u = 2 + 3 (t - 1). A falling trigger direction ignores the rise.
  for (const std::string direction : {"rising", "either", "falling"}) {
    SCOPED_TRACE(direction);
    const auto result = RunWithReset(Settings(2, 0.01), {.P = 2, .I = 3, .reset = direction}, 1);
    const bool resets = direction != "falling";
    for (size_t row = 0; row < result.log.rows(); ++row) {
      const double t = result.log.times()[row], u = result.log.value(row, 0);
      // At t = 1 the row may be the instant before the reset (5) or after it (2).
      if (resets && std::abs(t - 1) < 1e-9) {
        EXPECT_TRUE(std::abs(u - 5) < 1e-9 || std::abs(u - 2) < 1e-9) << "u = " << u;
        continue;
      }
      EXPECT_NEAR(u, t < 1 || !resets ? 2 + 3 * t : 2 + 3 * (t - 1), 1e-9) << "t = " << t;
    }
  }
}

TEST_P(PidDiagram, AResetRestartsTheFilterSoTheDerivativeDoesNotKick) {
  // r = 4, y = 0, P = 2, I = 1, D = 0.5, N = 2, c = 0.25: e_p = e = 4 and e_d = c r = 1, so
  //   x_i = 4t,  x_f = 1 - e^(-2t),  D part Kd N (e_d - x_f) = e^(-2t),  u = 8 + 4t + e^(-2t).
  // The reset at t = 1 sets x_i = 0 and x_f = e_d = 1, where x_f then stays: u = 8 + 4 (t - 1).
  const auto result = RunWithReset(
      Settings(2, 0.01), {.P = 2, .I = 1, .D = 0.5, .N = 2, .c = 0.25, .reset = "rising"}, 4);
  for (size_t row = 0; row < result.log.rows(); ++row) {
    const double t = result.log.times()[row], u = result.log.value(row, 0);
    if (std::abs(t - 1) < 1e-9) {  // the instant before the reset or after it
      EXPECT_TRUE(std::abs(u - 12 - std::exp(-2.0)) < 1e-8 || std::abs(u - 8) < 1e-8) << u;
      continue;
    }
    EXPECT_NEAR(u, t < 1 ? 8 + 4 * t + std::exp(-2 * t) : 8 + 4 * (t - 1), 1e-8) << "t = " << t;
  }
}

INSTANTIATE_TEST_SUITE_P(Solvers, PidDiagram, ::testing::Values("rk4", "dopri5"));

TEST(Pid, TrackingDrivesTheIntegralTowardsTheTrackInput) {
  // x_i' = Ki e + Kt (track - u): with e = 0 and u = x_i (P, D without error), Kt = 2.
  Pid pid(PidSettings{.I = 1, .tracking = "on", .Kt = 2});
  BlockHarness h(pid);
  h.SetChecked(true).SetInput("r", 0.0).SetInput("y", 0.0).SetInput("track", 3.0);
  h.SetContinuousState(testing::Vec({1, 0}));
  EXPECT_NEAR(h.Derivatives()[0], 2 * (3 - 1), 1e-15);
  EXPECT_FALSE(pid.output_port(0).feedthrough.DependsOn(pid.FindInput("track")));
}

TEST(Pid, AResetIsAnInputReadAtEventsOnly) {
  const Pid pid(PidSettings{.I = 1, .reset = "either"});
  EXPECT_TRUE(pid.has_state_reset());
  EXPECT_EQ(pid.num_zero_crossings(), 4);  // v - upper, v - lower, Ki e, the trigger
  EXPECT_EQ(pid.input_port(2).name, "reset");
  EXPECT_FALSE(pid.output_port(0).feedthrough.DependsOn(2));
  EXPECT_FALSE(Pid(PidSettings{}).has_state_reset());
}

TEST(Pid, RejectsBadParameters) {
  using testing::ExpectParameterError;
  ExpectParameterError([] { Pid(PidSettings{.lower = 1, .upper = 0}); }, "lower", "below upper");
  ExpectParameterError([] { Pid(PidSettings{.N = 0}); }, "N", "must be positive");
  ExpectParameterError([] { Pid(PidSettings{.form = "series"}); }, "form", "must be one of");
  ExpectParameterError([] { Pid(PidSettings{.anti_windup = "yes"}); }, "anti_windup",
                       "must be one of");
  ExpectParameterError([] { Pid(PidSettings{.Kb = -1}); }, "Kb", "non-negative");
  ExpectParameterError([] { Pid(PidSettings{.reset = "level"}); }, "reset", "must be one of");
}

}  // namespace
}  // namespace blocksim
