#pragma once
// Shared by the library's diagram tests: one fixed-step and one adaptive solver to run each
// diagram with, and the times at which a logged signal changes.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tests/core/diagram_runner.h"

namespace blocksim {

// rk4 at a step (7e-4 s) that divides none of the tests' switch times, so only the engine's
// events and located crossings put steps on them; or dopri5 at tight tolerances, its steps at
// most 0.01 s.
class SolverTest : public ::testing::TestWithParam<std::string> {
 protected:
  testing::RunResult Run(Diagram diagram, double stop, std::vector<LogRequest> logs) const {
    SimulatorConfig config;
    config.solver = GetParam();
    config.stop = stop;
    config.step = 7e-4;
    config.rtol = 1e-10;
    config.atol = 1e-12;
    config.max_step = 0.01;
    return testing::RunDiagram(std::move(diagram), config, std::move(logs));
  }
};

// The logged times at which `column` takes a new value.
inline std::vector<double> SwitchTimes(const SignalLog& log, const std::string& column) {
  const int c = log.FindColumn(column);
  std::vector<double> times;
  for (size_t row = 1; row < log.rows(); ++row) {
    if (log.value(row, c) != log.value(row - 1, c)) times.push_back(log.times()[row]);
  }
  return times;
}

}  // namespace blocksim
