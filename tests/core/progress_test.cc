// The progress callback, where the CLI checks its timeout and interrupts: about every 1 % of the
// simulated span, and at least every Simulator::kProgressSteps steps, so that a run crawling
// through tiny steps cannot hang past its timeout.

#include <gtest/gtest.h>

#include "tests/core/decay_diagram.h"

namespace blocksim {
namespace {

// 1e6 rk4 steps over 1 s: 1 % of the span is 10,000 steps, more than kProgressSteps, so the step
// count sets the rhythm: at least 1e6 / 4096 = 244 calls, each with a time inside the run.
TEST(Progress, IsReportedAtLeastEverySoManySteps) {
  CompiledModel model = CompiledModel::Compile(testing::Decay());
  Simulator simulator(
      model, SimulatorConfig{.solver = "rk4", .stop = 1.0, .step = 1e-6, .output_step = 0.1},
      {{"x.y", -1, "x"}});
  long calls = 0;
  double last = 0;
  simulator.SetProgressCallback([&](double time) {
    ++calls;
    EXPECT_GE(time, last);
    EXPECT_LE(time, 1.0);
    last = time;
  });
  const RunStats stats = simulator.Run();
  ASSERT_EQ(stats.steps, 1000000);
  EXPECT_GE(calls, stats.steps / Simulator::kProgressSteps);
}

}  // namespace
}  // namespace blocksim
