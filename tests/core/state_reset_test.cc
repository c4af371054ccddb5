// State resets at located events: a reset integrator (a bouncing ball, a sawtooth), a limited
// integrator, and the Zeno diagnostic when resets accumulate.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/base/errors.h"
#include "core/loader/diagram_loader.h"
#include "tests/core/diagram_runner.h"
#include "tests/support/source_tree.h"

namespace blocksim {
namespace {

using testing::AddBlock;
using testing::FinalValue;
using testing::RunDiagram;
using testing::RunResult;

constexpr double kGravity = 9.81;
constexpr double kDropHeight = 10;
constexpr double kRestitution = 0.8;

// examples/bouncing_ball.xml, with its stop time replaced.
RunResult RunBall(double stop, double output_step) {
  LoadedFile file =
      LoadDiagram(test_support::SourceDir() + "/examples/bouncing_ball.xml", StandardBlocks());
  file.loaded.config.stop = stop;
  file.loaded.config.output_step = output_step;
  CompiledModel model = CompileLoaded(std::move(file.diagram), file.loaded);
  Simulator simulator(model, file.loaded.config, file.loaded.logs);
  RunStats stats = simulator.Run();
  return {simulator.log(), stats};
}

// Dropped from h0: the first impact at t_1 = sqrt(2 h0 / g) with speed g t_1; each bounce leaves
// with e times the impact speed, so flight k (after bounce k) lasts 2 e^k t_1 and peaks at
// e^(2k) h0; bounce k + 1 comes at t_1 (1 + 2 (e + ... + e^k)).
double FirstImpact() { return std::sqrt(2 * kDropHeight / kGravity); }
double BounceTime(int k) {  // k = 1, 2, ...
  double t = FirstImpact();
  for (int j = 1; j < k; ++j) t += 2 * std::pow(kRestitution, j) * FirstImpact();
  return t;
}

TEST(StateReset, BouncingBallMatchesItsClosedFormOverTenBounces) {
  const double stop = 0.5 * (BounceTime(10) + BounceTime(11));
  const RunResult steps = RunBall(stop, 0);
  const int v = steps.log.FindColumn("v");
  std::vector<double> bounces, speeds;  // where v jumps up, and the speed it leaves with
  for (size_t row = 1; row < steps.log.rows(); ++row) {
    if (steps.log.value(row, v) > steps.log.value(row - 1, v) + 1e-3) {
      bounces.push_back(steps.log.times()[row]);
      speeds.push_back(steps.log.value(row, v));
    }
  }
  ASSERT_EQ(bounces.size(), 10u);
  for (int k = 1; k <= 10; ++k) {
    // Each impact is located to 1e-10 s and starts the next flight: the errors add up.
    EXPECT_NEAR(bounces[k - 1], BounceTime(k), 1e-8) << "bounce " << k;
    EXPECT_NEAR(speeds[k - 1], std::pow(kRestitution, k) * kGravity * FirstImpact(), 1e-7)
        << "bounce " << k;
  }
  // One located event per bounce: after the reset, h (an event tolerance below 0 and rising)
  // counts as risen at once.
  EXPECT_EQ(steps.stats.events, 10);

  // The heights of the flights, on a fine output grid (the apex is flat: 5e-5 s off it is
  // g (5e-5)^2 / 2 = 1.2e-8 m low).
  const RunResult grid = RunBall(stop, 1e-4);
  const int h = grid.log.FindColumn("h");
  for (int k = 1; k < 10; ++k) {
    double apex = -1;
    for (size_t row = 0; row < grid.log.rows(); ++row) {
      const double t = grid.log.times()[row];
      if (t > BounceTime(k) && t < BounceTime(k + 1)) apex = std::max(apex, grid.log.value(row, h));
    }
    EXPECT_NEAR(apex, std::pow(kRestitution, 2 * k) * kDropHeight, 2e-8) << "flight " << k;
  }
}

TEST(StateReset, ZenoBallEndsWithADiagnosticNamingTheBlock) {
  // The bounces accumulate at t_1 (1 + 2 e / (1 - e)) = 9 t_1 = 12.85 s.
  const double accumulation = FirstImpact() * (1 + 2 * kRestitution / (1 - kRestitution));
  try {
    RunBall(20, 0);
    FAIL() << "a run through the accumulation point finished";
  } catch (const SimulationError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("Zeno"), std::string::npos) << message;
    EXPECT_NE(message.find("block 'v'"), std::string::npos) << message;
    EXPECT_NEAR(error.time(), accumulation, 1e-6) << message;
  }
}

// x' = 1 from 0, reset to x0 = 0 when x - 1 rises through zero: x = t - floor(t).
TEST(StateReset, ResetIntegratorMakesASawtooth) {
  for (const std::string solver : {"euler", "rk4", "dopri5"}) {
    Diagram d("sawtooth");
    AddBlock(d, "one", "Constant", {{"value", std::vector<double>{1}}});
    AddBlock(d, "x", "Integrator", {{"reset", std::string("rising")}});
    AddBlock(d, "top", "Sum", {{"signs", std::string("+-")}});
    d.Connect("one.y", "x.u");
    d.Connect("x.y", "top.u1");
    d.Connect("one.y", "top.u2");
    d.Connect("top.y", "x.reset");
    SimulatorConfig config;
    config.solver = solver;
    config.stop = 3.5;
    config.step = 0.01;
    config.output_step = 0.01;
    const auto result = RunDiagram(std::move(d), config, {{"x.y", -1, "x"}});
    ASSERT_EQ(result.log.rows(), 351u);
    for (size_t row = 0; row < result.log.rows(); ++row) {
      const double t = result.log.times()[row];
      const double x = result.log.value(row, 0);
      const double whole = std::round(t);
      // At a whole second the row may be the instant before the reset (1) or after it (0).
      const bool at_reset = std::abs(t - whole) < 1e-9 && whole > 0;
      if (at_reset) {
        EXPECT_TRUE(std::abs(x) < 1e-9 || std::abs(x - 1) < 1e-9) << solver << " t = " << t;
      } else {
        EXPECT_NEAR(x, t - std::floor(t), 1e-9) << solver << " t = " << t;
      }
    }
  }
}

// x' = cos t within [-0.5, 0.5]: x = sin t until it reaches 0.5 at pi/6; held until cos t turns
// negative at pi/2; then x = sin t - 0.5 down to -0.5 at pi; held until cos t turns positive at
// 3 pi / 2; then x = sin t + 0.5.
double LimitedSine(double t) {
  if (t < M_PI / 6) return std::sin(t);
  if (t < M_PI / 2) return 0.5;
  if (t < M_PI) return std::sin(t) - 0.5;
  if (t < 1.5 * M_PI) return -0.5;
  return std::sin(t) + 0.5;
}

TEST(StateReset, LimitedIntegratorLeavesItsLimitsAtTheAnalyticTimes) {
  for (const std::string solver : {"rk4", "dopri5", "cash_karp54", "rosenbrock4"}) {
    Diagram d("limited");
    AddBlock(d, "cos", "Sine", {{"phase", M_PI / 2}});
    AddBlock(d, "x", "Integrator", {{"lower", -0.5}, {"upper", 0.5}});
    d.Connect("cos.y", "x.u");
    SimulatorConfig config;
    config.solver = solver;
    config.stop = 5.5;
    config.step = 1e-3;
    config.rtol = 1e-10;
    config.atol = 1e-12;
    // Every major step is logged, the located events among them.
    const auto result = RunDiagram(std::move(d), config, {{"x.y", -1, "x"}});
    double worst = 0;
    double first_upper = kNever, last_upper = -kNever, first_lower = kNever, last_lower = -kNever;
    for (size_t row = 0; row < result.log.rows(); ++row) {
      const double t = result.log.times()[row];
      const double x = result.log.value(row, 0);
      worst = std::max(worst, std::abs(x - LimitedSine(t)));
      if (x == 0.5) first_upper = std::min(first_upper, t), last_upper = std::max(last_upper, t);
      if (x == -0.5) first_lower = std::min(first_lower, t), last_lower = std::max(last_lower, t);
    }
    // rosenbrock4's own error is larger on a time-varying input: its time derivative is a
    // forward difference.
    const double own_error = solver == "rosenbrock4" ? 5e-6 : 1e-8;
    EXPECT_LT(worst, own_error) << solver;
    // Held exactly at each limit from the located arrival to the located departure. Arrivals
    // carry the solver's error in x over the slope there; departures depend on u alone.
    EXPECT_NEAR(first_upper, M_PI / 6, own_error) << solver;
    EXPECT_GE(last_upper, M_PI / 2 - 1e-12) << solver;
    EXPECT_LE(last_upper, M_PI / 2 + 2e-10) << solver;
    EXPECT_NEAR(first_lower, M_PI, own_error) << solver;
    EXPECT_GE(last_lower, 1.5 * M_PI - 1e-12) << solver;
    EXPECT_LE(last_lower, 1.5 * M_PI + 2e-10) << solver;
    EXPECT_NEAR(FinalValue(result.log, "x"), std::sin(5.5) + 0.5, own_error) << solver;
  }
}

}  // namespace
}  // namespace blocksim
