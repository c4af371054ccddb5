// The step profile of an adaptive run: an event reported against the block that switched, at its
// time; step counts and rejections that add up to the run's totals; and the state that must limit
// the step reported as limiting it.

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "tests/core/diagram_runner.h"

namespace blocksim {
namespace {

using testing::AddBlock;

struct ProfiledRun {
  RunStats stats;
  StepProfile profile;
  std::string limiting_description;  // of the state that limited most steps in the window below
  int window_steps = 0;              // the steps in the window
  int limited_by_it = 0;             // how many of them that state limited
};

// Runs `diagram` with the profile on; `window` bounds the steps whose limiting states count.
ProfiledRun RunProfiled(Diagram diagram, const SimulatorConfig& config, double window) {
  const CompiledModel model = CompiledModel::Compile(std::move(diagram));
  Simulator simulator(model, config, {});
  simulator.EnableStepProfile(true);
  ProfiledRun run{simulator.Run(), *simulator.step_profile(), "", 0, 0};
  std::map<int, int> counts;
  for (const ProfiledStep& step : run.profile.steps) {
    if (step.time > window) continue;
    ++counts[step.limiting_state];
    ++run.window_steps;
  }
  int most = -1;
  for (const auto& [state, count] : counts) {
    if (most < 0 || count > counts[most]) most = state;
  }
  if (most >= 0) {
    run.limiting_description = model.DescribeContinuousState(most);
    run.limited_by_it = counts[most];
  }
  return run;
}

// The totals of the profile are the run's: every accepted step once, every refused trial once,
// and the steps tile [start, stop].
void ExpectTotalsAgree(const ProfiledRun& run, const SimulatorConfig& config) {
  ASSERT_EQ(static_cast<long>(run.profile.steps.size()), run.stats.steps);
  EXPECT_EQ(static_cast<long>(run.profile.events.size()), run.stats.events);
  long rejected = 0;
  double covered = 0;
  for (const ProfiledStep& step : run.profile.steps) {
    rejected += step.rejected;
    covered += step.size;
  }
  EXPECT_EQ(rejected, run.stats.rejected_steps);
  EXPECT_NEAR(covered, config.stop - config.start, 1e-12);
  EXPECT_EQ(run.profile.steps.back().time, config.stop);
}

// y = Sign(t - 0.5), which switches once, at t = 0.5, and its integral.
Diagram SignOfClock() {
  Diagram d("sign_of_clock");
  AddBlock(d, "clock", "Clock");
  AddBlock(d, "half", "Constant", {{"value", std::vector<double>{0.5}}});
  AddBlock(d, "minus", "Sum", {{"signs", std::string("+-")}});
  AddBlock(d, "sign", "Sign");
  AddBlock(d, "area", "Integrator");
  d.Connect("clock.y", "minus.u1");
  d.Connect("half.y", "minus.u2");
  d.Connect("minus.y", "sign.u");
  d.Connect("sign.y", "area.u");
  return d;
}

TEST(StepProfile, SignOfClockReportsItsEventAtTheSwitch) {
  SimulatorConfig config;
  config.solver = "dopri5";
  config.stop = 1;
  const CompiledModel probe = CompiledModel::Compile(SignOfClock());
  const ProfiledRun run = RunProfiled(SignOfClock(), config, config.stop);
  ExpectTotalsAgree(run, config);
  ASSERT_EQ(run.profile.events.size(), 1u);
  EXPECT_NEAR(run.profile.events[0].time, 0.5, config.event_tolerance);
  EXPECT_EQ(probe.block_name(run.profile.events[0].block), "sign");
}

// x' = -100 x and z' = -0.1 z, both from 1, decoupled.
Diagram FastAndSlow() {
  Diagram d("fast_and_slow");
  AddBlock(d, "fast", "Integrator", {{"x0", 1.0}});
  AddBlock(d, "fast_rate", "Gain", {{"k", -100.0}});
  AddBlock(d, "slow", "Integrator", {{"x0", 1.0}});
  AddBlock(d, "slow_rate", "Gain", {{"k", -0.1}});
  d.Connect("fast.y", "fast_rate.u");
  d.Connect("fast_rate.y", "fast.u");
  d.Connect("slow.y", "slow_rate.u");
  d.Connect("slow_rate.y", "slow.u");
  return d;
}

TEST(StepProfile, TheFastStateLimitsTheStep) {
  // A step h of a fifth-order pair errs by about (lambda h)^5 times the state, so the fast
  // state's error is 1000^5 times the slow one's at any step: it limits every step while it is
  // well above the tolerance (exp(-100 t) is 1e-8 at t = 0.18).
  SimulatorConfig config;
  config.stop = 1;
  for (const std::string solver : {"dopri5", "cash_karp54", "rosenbrock4"}) {
    config.solver = solver;
    const ProfiledRun run = RunProfiled(FastAndSlow(), config, 0.1);
    ExpectTotalsAgree(run, config);
    EXPECT_EQ(run.limiting_description, "block 'fast' state 'x1'") << solver;
    EXPECT_GT(run.window_steps, 5) << solver;
    EXPECT_EQ(run.limited_by_it, run.window_steps) << solver;
    EXPECT_TRUE(run.profile.events.empty());
  }
}

TEST(StepProfile, OffByDefaultAndWithoutErrorEstimateForFixedSteps) {
  Diagram d("decay");
  AddBlock(d, "x", "Integrator", {{"x0", 1.0}});
  AddBlock(d, "minus", "Gain", {{"k", -1.0}});
  d.Connect("x.y", "minus.u");
  d.Connect("minus.y", "x.u");
  const CompiledModel model = CompiledModel::Compile(std::move(d));
  SimulatorConfig config;
  config.stop = 0.01;
  config.step = 1e-3;
  Simulator simulator(model, config, {});
  simulator.Run();
  EXPECT_EQ(simulator.step_profile(), nullptr);
  simulator.EnableStepProfile(true);
  simulator.Run();
  ASSERT_EQ(simulator.step_profile()->steps.size(), 10u);
  for (const ProfiledStep& step : simulator.step_profile()->steps) {
    EXPECT_EQ(step.limiting_state, -1);
    EXPECT_EQ(step.rejected, 0);
  }
}

}  // namespace
}  // namespace blocksim
