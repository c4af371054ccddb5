// Discrete states update exactly at their sample hits, whatever the solver's own steps.

#include <gtest/gtest.h>

#include <cmath>

#include "tests/core/diagram_runner.h"

namespace blocksim {
namespace {

using testing::AddBlock;
using testing::RunDiagram;

// A zero-order hold at 0.1 s sampling the clock: at t = k 0.1 its output is k 0.1 (it samples
// its input at the hit, then holds), and in between it keeps the last sample.
void ExpectSamplesAtTenthsOfASecond(const std::string& solver, double step) {
  Diagram d("zoh");
  AddBlock(d, "clock", "Clock");
  AddBlock(d, "hold", "ZeroOrderHold", {{"period", 0.1}});
  d.Connect("clock.y", "hold.u");
  SimulatorConfig config;
  config.solver = solver;
  config.stop = 1.0;
  config.step = step;
  const auto result = RunDiagram(std::move(d), config, {{"hold.y", -1, "held"}});
  const SignalLog& log = result.log;
  int hits = 0;
  for (size_t row = 0; row < log.rows(); ++row) {
    const double t = log.times()[row];
    const double k = std::round(t / 0.1);
    if (std::abs(t - k * 0.1) < 1e-12) {
      ++hits;
      EXPECT_NEAR(log.value(row, 0), k * 0.1, 1e-12) << solver << " at t = " << t;
    } else {
      EXPECT_NEAR(log.value(row, 0), std::floor(t / 0.1 + 1e-9) * 0.1, 1e-12)
          << solver << " held value at t = " << t;
    }
  }
  EXPECT_EQ(hits, 11) << solver << ": every hit 0, 0.1, ..., 1.0 is a major step";
}

TEST(SampleHits, ZeroOrderHoldWithFixedStepNotDividingThePeriod) {
  ExpectSamplesAtTenthsOfASecond("rk4", 0.03);
}

TEST(SampleHits, ZeroOrderHoldWithEuler) { ExpectSamplesAtTenthsOfASecond("euler", 0.07); }

TEST(SampleHits, ZeroOrderHoldWithAdaptiveSolvers) {
  ExpectSamplesAtTenthsOfASecond("dopri5", 0.5);
  ExpectSamplesAtTenthsOfASecond("cash_karp54", 0.5);
}

TEST(OutputGrid, RowsLandOnTheGridAndMatchTheSolution) {
  // x' = 1: the log on a 0.25 s grid from an adaptive run holds x = t at every grid time.
  Diagram d("ramp");
  AddBlock(d, "one", "Constant", {{"value", 1.0}});
  AddBlock(d, "x", "Integrator");
  d.Connect("one.y", "x.u");
  SimulatorConfig config;
  config.solver = "dopri5";
  config.stop = 2.0;
  config.output_step = 0.25;
  const auto result = RunDiagram(std::move(d), config, {{"x.y", -1, "x"}});
  ASSERT_EQ(result.log.rows(), 9u);
  for (size_t row = 0; row < result.log.rows(); ++row) {
    EXPECT_DOUBLE_EQ(result.log.times()[row], 0.25 * row);
    EXPECT_NEAR(result.log.value(row, 0), 0.25 * row, 1e-12);
  }
}

}  // namespace
}  // namespace blocksim
