// The sampled PID against the closed forms of its recursions on a constant error, its reset, and
// its anti-windup against the continuous hand computation as the sample time shrinks.

#include "blocks/discrete/discrete_pid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "blocks/math/transfer_function.h"
#include "blocks/sources/constant.h"
#include "blocks/sources/step.h"
#include "tests/blocks/block_test_util.h"
#include "tests/core/diagram_runner.h"

namespace blocksim {
namespace {

using testing::RunDiagram;

struct PidRun {
  std::vector<double> times;
  std::vector<double> u;
};

// `pid` between a reference `r` (a step at `r_time` from r_before to r_after) and y = 0, run with
// rk4 (step 1e-3, which the sample hits need not divide) to `stop`.
PidRun RunOpenLoop(const DiscretePidSettings& pid, double stop, double r_time = 0,
                   double r_before = 1, double r_after = 1, double reset_time = -1) {
  Diagram d("pid");
  d.Add<Step>("r", StepSettings{.time = r_time, .before = r_before, .after = r_after});
  d.Add<Constant>("y", ConstantSettings{.value = {0}});
  d.Add<DiscretePid>("pid", pid);
  d.Connect("r.y", "pid.r");
  d.Connect("y.y", "pid.y");
  if (reset_time >= 0) {
    d.Add<Step>("reset", StepSettings{.time = reset_time, .before = 0, .after = 1});
    d.Connect("reset.y", "pid.reset");
  }
  SimulatorConfig config;
  config.solver = "rk4";
  config.stop = stop;
  config.step = 1e-3;
  const auto result = RunDiagram(std::move(d), config, {{"pid.u", -1, "u"}});
  return {result.log.times(), result.log.Column(0)};
}

// The logged u at hit k (t_k = offset + k T).
double AtHit(const PidRun& run, double time) {
  for (size_t i = 0; i < run.times.size(); ++i) {
    if (std::abs(run.times[i] - time) < 1e-12) return run.u[i];
  }
  ADD_FAILURE() << "no logged row at t = " << time;
  return NAN;
}

TEST(DiscretePid, EachRuleOnAConstantErrorIsItsClosedForm) {
  // e = e_d = 1 (r = 1, y = 0, b = c = 1), ideal form P = 2, I = 3, D = 0.1, N = 20, T = 0.01:
  // Ki = 6, Kd = 0.2, T N = 0.2. With e[-1] = 0:
  //   integral   forward 6 T k, backward 6 T (k + 1), trapezoidal 6 T (k + 1/2)
  //   filter     forward x_f[k] = 1 - 0.8^k, backward 1 - (1/1.2)^(k+1),
  //              trapezoidal x_f[k] = 1 - (1 - 0.1/1.1) q^k, q = 0.9 / 1.1
  //   u[k] = 2 + integral + Kd N (1 - x_f[k]) = 2 + integral + 4 (1 - x_f[k]).
  struct Case {
    std::string method;
    double now;
    std::function<double(int)> filter_left;  // 1 - x_f[k]
  };
  const std::vector<Case> cases = {
      {"forward", 0, [](int k) { return std::pow(0.8, k); }},
      {"backward", 1, [](int k) { return std::pow(1 / 1.2, k + 1); }},
      {"trapezoidal", 0.5, [](int k) { return (1 - 0.1 / 1.1) * std::pow(0.9 / 1.1, k); }}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.method);
    DiscretePidSettings s;
    s.form = "ideal";
    s.P = 2;
    s.I = 3;
    s.D = 0.1;
    s.N = 20;
    s.method = c.method;
    s.period = 0.01;
    s.offset = 0.005;
    const PidRun run = RunOpenLoop(s, 0.2);
    for (int k = 0; k < 19; ++k) {
      const double expected = 2 + 6 * 0.01 * (k + c.now) + 4 * c.filter_left(k);
      EXPECT_NEAR(AtHit(run, 0.005 + 0.01 * k), expected, 1e-12) << "k = " << k;
    }
  }
}

TEST(DiscretePid, ARisingResetRestartsTheIntegralWithoutAKick) {
  // PI + D (parallel P = 1, I = 2, D = 0.5, N = 10) on e = 1, T = 0.1 (T N = 1), forward: the
  // integral is 0.2 k and the filter x_f = 0, 1, 1, ... (u[0] carries the kick Kd N = 5). The
  // reset (0 -> 1 at t = 0.52) fires at t_5 = 0.55: the integral restarts from 0 and the filter
  // from e_d = 1, so u[5 + j] = 1 + 0.2 j with no derivative.
  DiscretePidSettings s;
  s.P = 1;
  s.I = 2;
  s.D = 0.5;
  s.N = 10;
  s.period = 0.1;
  s.offset = 0.05;
  s.reset = "rising";
  const PidRun run = RunOpenLoop(s, 1, 0, 1, 1, 0.52);
  EXPECT_NEAR(AtHit(run, 0.05), 1 + 5, 1e-12);    // k = 0
  EXPECT_NEAR(AtHit(run, 0.45), 1 + 0.8, 1e-12);  // k = 4
  for (int j = 0; j < 5; ++j) EXPECT_NEAR(AtHit(run, 0.55 + 0.1 * j), 1 + 0.2 * j, 1e-12);
}

TEST(DiscretePid, BackCalculationLeavesSaturationAsTheContinuousPidAsTheSampleTimeShrinks) {
  // The continuous hand computation of tests/blocks/primitives/pid_test.cc (P = 0.5, I = 1,
  // upper 1, Kb = 0.25, e = 1 then -1 from t = 2): u leaves the limit at
  // t = 2 + 4 ln((x_i(2) + 2.5) / 4), x_i(2) = 4.5 - 4 e^(-0.375). The sampled controller leaves
  // it within a few periods of that, closer as T shrinks.
  const double x_i2 = 4.5 - 4 * std::exp(-0.375);
  const double continuous = 2 + 4 * std::log((x_i2 + 2.5) / 4);
  double previous_miss = INFINITY;
  for (double period : {0.02, 0.005, 0.001}) {
    SCOPED_TRACE(period);
    DiscretePidSettings s;
    s.P = 0.5;
    s.I = 1;
    s.upper = 1;
    s.anti_windup = "back-calculation";
    s.Kb = 0.25;
    s.period = period;
    s.offset = period / 2;  // no hit at t = 0, where the engine has not yet set the step's mode
    const PidRun run = RunOpenLoop(s, 4, 2, 1, -1);
    double leave = NAN;
    for (size_t i = 0; i < run.times.size(); ++i) {
      if (run.times[i] > 2 && run.u[i] < 1 - 1e-9) {
        leave = run.times[i];
        break;
      }
    }
    const double miss = std::abs(leave - continuous);
    EXPECT_LT(miss, 3 * period);
    EXPECT_LT(miss, previous_miss);
    previous_miss = miss;
  }
}

TEST(DiscretePid, ClampingHoldsTheIntegralAtTheLimit) {
  // Forward rule, T = 0.1, hits at 0.05 + 0.1 k, P = 0.45, I = 1, upper 1, e = 1 until t = 2
  // then -1: x_i = 0.1 k until v = 0.45 + x_i passes 1 (v = 1.05 at k = 6, u limited); from then
  // x_i is held at 0.6, since each step (T e[k-1] = +0.1) would push further. At t = 2.05 the
  // step still uses e[19] = 1 and is held: v = -0.45 + 0.6 = 0.15; at t = 2.15 it uses
  // e[20] = -1: v = -0.45 + 0.5 = 0.05.
  DiscretePidSettings s;
  s.P = 0.45;
  s.I = 1;
  s.upper = 1;
  s.anti_windup = "clamping";
  s.period = 0.1;
  s.offset = 0.05;
  const PidRun run = RunOpenLoop(s, 2.5, 2, 1, -1);
  EXPECT_NEAR(AtHit(run, 0.55), 0.95, 1e-12);
  EXPECT_NEAR(AtHit(run, 0.65), 1, 1e-12);  // v = 1.05, limited
  EXPECT_NEAR(AtHit(run, 1.95), 1, 1e-12);  // held at x_i = 0.6
  EXPECT_NEAR(AtHit(run, 2.05), 0.15, 1e-12);
  EXPECT_NEAR(AtHit(run, 2.15), 0.05, 1e-12);
}

TEST(DiscretePid, RejectsBadParameters) {
  using testing::ExpectParameterError;
  DiscretePidSettings s;
  s.method = "rk4";
  ExpectParameterError([&] { DiscretePid{s}; }, "method", "must be one of");
  s = {};
  s.period = -1;
  ExpectParameterError([&] { DiscretePid{s}; }, "period", "must be positive");
  s = {};
  s.upper = -INFINITY;
  ExpectParameterError([&] { DiscretePid{s}; }, "lower", "below upper");
}

}  // namespace
}  // namespace blocksim
