// The adaptive solvers report the trial steps their error control refused. Each trial step,
// accepted or refused, costs a fixed number of right-hand sides, so the count is checked against
// the evaluations the run made.

#include <gtest/gtest.h>

#include "tests/core/decay_diagram.h"
#include "tests/core/diagram_runner.h"

namespace blocksim {
namespace {

using testing::RunDiagram;

// x' = -x from x(0) = 1, asked to start with a step of 1 s at a tolerance of 1e-9: a step that
// long is off by about h^5 / 120 = 8e-3 (the first term dopri5's fourth order misses), so the
// error control must refuse it, and shorter ones after it, before the first step is accepted.
RunStats DecayRun(const std::string& solver) {
  SimulatorConfig config;
  config.solver = solver;
  config.stop = 2;
  config.step = 1;
  config.max_step = 10;  // not the limit on the first step: its error is what refuses it
  config.rtol = 1e-9;
  config.atol = 1e-12;
  config.output_step = 0;  // a log row per step: no state inside a step is asked for
  return RunDiagram(testing::Decay(), config, {{"x.y", -1, "x"}}).stats;
}

// Cash-Karp: six stages a trial step, none reused.
TEST(RejectedSteps, CashKarp54CountsEveryRefusedTrial) {
  const RunStats stats = DecayRun("cash_karp54");
  EXPECT_GT(stats.rejected_steps, 0);
  EXPECT_EQ(stats.derivative_evaluations, 6 * (stats.steps + stats.rejected_steps));
}

// Dormand-Prince: seven stages, the first of a trial the last of the accepted step before (first
// same as last), so six new ones a trial, plus one to start after each restart of the stepper
// (the run's start, and the last step cut to land on the stop time).
TEST(RejectedSteps, Dopri5CountsEveryRefusedTrial) {
  const RunStats stats = DecayRun("dopri5");
  EXPECT_GT(stats.rejected_steps, 0);
  const long restarts = stats.derivative_evaluations - 6 * (stats.steps + stats.rejected_steps);
  EXPECT_GE(restarts, 1);
  EXPECT_LE(restarts, 2);
}

// Rosenbrock: the derivative at the step's start, the Jacobian by forward differences (the
// derivative there again, one shifted point per state and one shifted time: 1 + n + 1), and five
// stages: n + 8 a trial, 9 for this one state.
TEST(RejectedSteps, Rosenbrock4CountsEveryRefusedTrial) {
  const RunStats stats = DecayRun("rosenbrock4");
  EXPECT_GT(stats.rejected_steps, 0);
  EXPECT_EQ(stats.derivative_evaluations, 9 * (stats.steps + stats.rejected_steps));
}

// The fixed-step solvers refuse nothing.
TEST(RejectedSteps, NoneForFixedSteps) {
  for (const char* solver : {"euler", "rk4"}) EXPECT_EQ(DecayRun(solver).rejected_steps, 0);
}

}  // namespace
}  // namespace blocksim
