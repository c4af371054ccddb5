// Zero crossings: located to the event tolerance, and adaptive runs that do not crawl through
// discontinuities.

#include <gtest/gtest.h>

#include <cmath>

#include "tests/core/diagram_runner.h"

namespace blocksim {
namespace {

using testing::AddBlock;
using testing::FinalValue;
using testing::RunDiagram;

// The relay oscillator x'' = -sgn(x), x(0) = 1, x'(0) = 0. Between switches x is a parabola:
// x = 1 - t^2/2 reaches 0 at t = sqrt(2) with x' = -sqrt(2); by symmetry each half swing then
// takes 2 sqrt(2), so x crosses zero at t_k = (2k + 1) sqrt(2).
Diagram RelayOscillator() {
  Diagram d("relay");
  AddBlock(d, "v", "Integrator", {{"x0", 0.0}});
  AddBlock(d, "x", "Integrator", {{"x0", 1.0}});
  AddBlock(d, "relay", "Sign");
  AddBlock(d, "minus", "Gain", {{"k", -1.0}});
  d.Connect("v.y", "x.u");
  d.Connect("x.y", "relay.u");
  d.Connect("relay.y", "minus.u");
  d.Connect("minus.y", "v.u");
  return d;
}

SimulatorConfig Adaptive(double stop) {
  SimulatorConfig config;
  config.solver = "dopri5";
  config.stop = stop;
  config.step = 1e-3;
  config.rtol = 1e-10;
  config.atol = 1e-12;
  // Each located switch starts the next swing; tight location keeps the later switches, which
  // inherit every earlier error, within a nanosecond too.
  config.event_tolerance = 1e-12;
  return config;
}

// The logged times at which the column changes value.
std::vector<double> SwitchTimes(const SignalLog& log, const std::string& column) {
  std::vector<double> times;
  const int c = log.FindColumn(column);
  for (size_t row = 1; row < log.rows(); ++row) {
    if (log.value(row, c) != log.value(row - 1, c)) times.push_back(log.times()[row]);
  }
  return times;
}

TEST(ZeroCrossings, RelaySwitchesAreLocatedToOneNanosecond) {
  const auto result =
      RunDiagram(RelayOscillator(), Adaptive(12.0), {{"relay.y", -1, "relay"}, {"x.y", -1, "x"}});
  const std::vector<double> switches = SwitchTimes(result.log, "relay");
  ASSERT_EQ(switches.size(), 4u);  // (2k + 1) sqrt(2) for k = 0..3; 9 sqrt(2) > 12
  for (size_t k = 0; k < switches.size(); ++k) {
    EXPECT_NEAR(switches[k], (2.0 * k + 1) * std::sqrt(2.0), 1e-9) << "switch " << k;
  }
  EXPECT_EQ(result.stats.events, 4);
}

TEST(ZeroCrossings, FixedStepRunsLocateThemToo) {
  auto config = Adaptive(5.0);
  config.solver = "rk4";
  config.step = 0.01;
  const auto result = RunDiagram(RelayOscillator(), config, {{"relay.y", -1, "relay"}});
  const std::vector<double> switches = SwitchTimes(result.log, "relay");
  ASSERT_EQ(switches.size(), 2u);
  // RK4 integrates each parabola exactly, so only the bisection's width remains.
  EXPECT_NEAR(switches[0], std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(switches[1], 3 * std::sqrt(2.0), 1e-9);
}

// The search for a crossing runs on the step's cubic Hermite: two derivative evaluations for the
// step's end rates, then one rk4 sub-step (4) at each end of the bracket to check it on the
// method's own states, and one (4) to cut the step there: 14 in all. A bisection on rk4
// sub-steps took 4 for each of its ~30 halvings (0.01 s down to 1e-12). The exact-zero probe at
// the new mode costs none of the counted evaluations.
TEST(ZeroCrossings, TheSearchCostsAFewEvaluationsPerEvent) {
  auto config = Adaptive(5.0);
  config.solver = "rk4";
  config.step = 0.01;
  const auto result = RunDiagram(RelayOscillator(), config, {{"relay.y", -1, "relay"}});
  ASSERT_EQ(result.stats.events, 2);
  EXPECT_LE(result.stats.derivative_evaluations, 4 * result.stats.steps + 2 * 14);
}

TEST(ZeroCrossings, AdaptiveStepsThroughARelayStayBounded) {
  // Between switches the solution is a parabola, which dopri5 integrates exactly: its steps grow
  // to the run's length unless something holds them back. Each switch restarts the stepper from
  // the step size it had, so the count grows by a handful per switch. Bound: 25 steps per switch
  // (7 switches in 20 s) — a solver stepping blindly across sgn(x) would need thousands.
  const auto result = RunDiagram(RelayOscillator(), Adaptive(20.0), {{"x.y", -1, "x"}});
  EXPECT_EQ(result.stats.events, 7);
  EXPECT_LT(result.stats.steps, 25 * 7);
}

TEST(ZeroCrossings, SaturatedSineIntegratesWithoutCrawling) {
  // x' = sat(2 sin t, -1, 1). Over a whole period the integrand is odd about t = pi, so x returns
  // to 0 after each period; the saturation's edges are crossed four times per period.
  Diagram d("saturated");
  AddBlock(d, "sine", "Sine", {{"amplitude", 2.0}, {"frequency", 1.0}});
  AddBlock(d, "limit", "Saturation", {{"lower", -1.0}, {"upper", 1.0}});
  AddBlock(d, "x", "Integrator");
  d.Connect("sine.y", "limit.u");
  d.Connect("limit.y", "x.u");
  auto config = Adaptive(4 * M_PI);
  config.rtol = 1e-8;
  const auto result = RunDiagram(std::move(d), config, {{"x.y", -1, "x"}});
  EXPECT_EQ(result.stats.events, 8);
  // The solution is continuous across the edges, so location errors do not add up; what is left
  // is the integration error, rtol 1e-8 on |x| up to 2.4 over eight restarted stretches.
  EXPECT_NEAR(FinalValue(result.log, "x"), 0.0, 1e-6);
  // The smooth sine alone takes about 100 steps at rtol 1e-8 over two periods; each edge may add
  // a few restarts, never hundreds, and a restart's first trial (at the step size from before the
  // edge) may be refused, but not over and over.
  EXPECT_LT(result.stats.steps, 400);
  EXPECT_LE(result.stats.rejected_steps, result.stats.events);
}

TEST(TimeEvents, AStepSwitchIsAMajorStep) {
  // The lag driven by a step at 0.37 s: with rk4 at h = 0.1 the switch is not on the grid, yet a
  // major step must land on it, so the response starts exactly there.
  Diagram d("step");
  AddBlock(d, "step", "Step", {{"time", 0.37}, {"before", 0.0}, {"after", 1.0}});
  AddBlock(d, "x", "Integrator");
  d.Connect("step.y", "x.u");
  SimulatorConfig config;
  config.solver = "rk4";
  config.stop = 1.0;
  config.step = 0.1;
  const auto result = RunDiagram(std::move(d), config, {{"x.y", -1, "x"}});
  bool landed = false;
  for (double t : result.log.times()) landed = landed || t == 0.37;
  EXPECT_TRUE(landed);
  EXPECT_NEAR(FinalValue(result.log, "x"), 1.0 - 0.37, 1e-12);  // the ramp t - 0.37, exactly
}

}  // namespace
}  // namespace blocksim
