// Time on the step grid and the log's grid: step k's time comes from k, not from adding the step
// k times, so grid times are the doubles nearest to their decimal values and print as written;
// a run whose time could not advance at double precision is refused before it starts.

#include "core/time_grid.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "core/base/errors.h"
#include "core/base/numbers.h"
#include "core/loader/diagram_loader.h"
#include "tests/core/decay_diagram.h"
#include "tests/support/error_expectations.h"
#include "tests/support/source_tree.h"

namespace blocksim {
namespace {

using testing::Decay;
using testing::RunDiagram;
using testing::RunResult;

TEST(TimeGrid, DecimalGridTimesAreTheNearestDoubles) {
  // k / 1000 is one correctly rounded division of exact integers: the double nearest to the
  // decimal k * 0.001. Adding 0.001 nine times, or 9 * 0.001, gives 0.009000000000000001.
  const TimeGrid grid(0, 1e-3);
  EXPECT_EQ(FormatNumber(grid.At(9)), "0.009");
  for (std::int64_t k = 0; k <= 1000000; ++k) ASSERT_EQ(grid.At(k), k / 1000.0) << k;
  // With a start: (25 + 3 k) / 10 for start 2.5 and step 0.3.
  const TimeGrid shifted(2.5, 0.3);
  for (std::int64_t k = 0; k <= 1000; ++k) ASSERT_EQ(shifted.At(k), (25 + 3 * k) / 10.0) << k;
  EXPECT_EQ(FormatNumber(shifted.At(7)), "4.6");
  // Before zero: (-10 + k) / 10 for start -1 and step 0.1; 13 * 0.1 - 1 is 0.30000000000000004.
  const TimeGrid negative(-1, 0.1);
  EXPECT_EQ(negative.At(13), 0.3);
  EXPECT_EQ(negative.At(3), -0.7);
  EXPECT_EQ(negative.IndexAtOrBefore(0.3), 13);
}

TEST(TimeGrid, IndicesRoundTripFarFromZero) {
  // At 1e7 a unit in the last place is 1.9e-9 s, so (t - start) / step is off by about 1e-5
  // of a step: the index must come from the grid times, not from the quotient alone.
  const TimeGrid grid(1e7, 1e-4);
  for (std::int64_t k = 0; k <= 100000; ++k) {
    ASSERT_LT(grid.At(k), grid.At(k + 1)) << k;
    ASSERT_EQ(grid.IndexAtOrBefore(grid.At(k)), k) << k;
  }
  EXPECT_EQ(grid.IndexAtOrBefore(1e7 - 1e-9), -1);
}

TEST(TimeGrid, OtherGridsTakeOneRounding) {
  const double third = 1.0 / 3;  // no short decimal
  const TimeGrid grid(0, third);
  EXPECT_EQ(grid.At(3), std::fma(3.0, third, 0.0));
  EXPECT_EQ(grid.IndexAtOrBefore(grid.At(300)), 300);
}

TEST(TimeGrid, FixedStepsAndLogRowsPrintAsWritten) {
  SimulatorConfig config;
  config.stop = 1;
  config.step = 1e-3;
  const RunResult every_step = RunDiagram(Decay(), config, {{"x.y", -1, "x"}});
  ASSERT_EQ(every_step.log.rows(), 1001u);
  for (size_t k = 0; k < every_step.log.rows(); ++k) {
    ASSERT_EQ(every_step.log.times()[k], k / 1000.0) << k;
  }
  config.solver = "dopri5";
  config.output_step = 1e-3;
  const RunResult grid_rows = RunDiagram(Decay(), config, {{"x.y", -1, "x"}});
  ASSERT_EQ(grid_rows.log.rows(), 1001u);
  for (size_t j = 0; j < grid_rows.log.rows(); ++j) {
    ASSERT_EQ(grid_rows.log.times()[j], j / 1000.0) << j;
  }
}

TEST(TimeGrid, FixedStepRunFarFromZeroAdvances) {
  // rk4 from t = 1e7 with h = 1e-4 once stopped at its first step: the quotient put the current
  // time one step back, so the next step ended where it started.
  SimulatorConfig config;
  config.start = 1e7;
  config.stop = 1e7 + 0.01;
  config.step = 1e-4;
  const RunResult result = RunDiagram(Decay(), config, {{"x.y", -1, "x"}});
  EXPECT_EQ(result.stats.steps, 100);
  EXPECT_EQ(result.log.times().back(), config.stop);
}

::testing::AssertionResult RefusedWith(const SimulatorConfig& config, const std::string& fragment) {
  CompiledModel model = CompiledModel::Compile(Decay());
  return test_support::FailsAt([&] { Simulator(model, config, {}); }, "", {fragment});
}

TEST(TimeGrid, IntervalsBelowTheTimeResolutionAreRefused) {
  // At t = 1e7 the resolution is 1000 * 2.2e-16 * 1e7 = 2.22e-6 s.
  SimulatorConfig config;
  config.start = 1e7;
  config.stop = 1e7 + 1;
  config.step = 1e-6;
  EXPECT_TRUE(RefusedWith(config,
                          "step 1e-06 s is below the time resolution at the run's "
                          "times, 2.22e-06 s at t = 10000001"));
  config.step = 1e-4;
  config.output_step = 1e-300;
  EXPECT_TRUE(RefusedWith(config, "output-step 1e-300 s is below the time resolution"));
  config.output_step = 0;
  config.solver = "dopri5";
  config.max_step = 1e-7;
  EXPECT_TRUE(RefusedWith(config, "max-step 1e-07 s is below the time resolution"));
  // A start far from 0 once made the end tolerance (1e-12 |stop|) swallow the whole run.
  config = {};
  config.start = 1e13;
  config.stop = 1e13 + 1;
  EXPECT_TRUE(RefusedWith(config, "the span stop - start, 1 s is below the time resolution"));
}

TEST(TimeGrid, FuzzFindingSamplePeriodBelowTheResolutionIsRefused) {
  // A Zero-Order Hold sampling every 1e-20 s at t = 1: its next hit rounded to the current
  // time, and `blocksim run` logged t = 1 forever.
  const std::string path =
      test_support::SourceDir() + "/tests/fuzz/findings/sample_period_below_time_resolution.xml";
  LoadedFile file = LoadDiagram(path, StandardBlocks());
  const CompiledModel model = CompileLoaded(std::move(file.diagram), file.loaded);
  EXPECT_TRUE(test_support::FailsAt([&] { Simulator(model, file.loaded.config, {}); },
                                    path + ":10:5",
                                    {"block 'z': sample period 1e-20 s is below the time "
                                     "resolution at the run's times, 2.22e-13 s at t = 1.001",
                                     "its sample hits could not advance time"}));
}

}  // namespace
}  // namespace blocksim
