// Time as `blocksim run` writes it and refuses it: grid times in signals.csv as written by hand,
// and a run whose time could not advance refused before anything is written.

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>

#include "tests/cli/cli_fixture.h"

namespace blocksim {
namespace {

TEST(TimeGridCli, GridTimesPrintAsWritten) {
  // tests/cli/data/first_order.xml: rk4 with step 0.001, a row per step. Step 9 once read
  // 0.009000000000000001 (9 * 0.001 in doubles); from the step count it is 0.009.
  test_support::ScratchDir dir;
  const CliResult result = Cli({"run", DataFile("first_order.xml"), "-o", dir.path(), "-q"});
  ASSERT_EQ(result.code, 0) << result.err;
  const std::string csv = test_support::ReadFile(dir.path() + "/first_order/signals.csv");
  std::istringstream lines(csv);
  std::string line;
  std::getline(lines, line);  // the header
  for (int k = 0; std::getline(lines, line); ++k) {
    // Row k's time is k / 1000, as its shortest text k thousandths: "0", "0.001", ... "0.1".
    std::ostringstream time;
    time << k / 1000.0;
    ASSERT_EQ(line.substr(0, line.find(',')), time.str()) << "row " << k;
  }
  EXPECT_NE(csv.find("\n0.009,"), std::string::npos);
}

TEST(TimeGridCli, FuzzFindingSamplePeriodBelowTheResolutionIsRefusedBeforeTheRun) {
  // It once logged t = 1 forever. Now `validate` and `run` refuse it at the block, and the run
  // writes nothing.
  const std::string file =
      test_support::SourceDir() + "/tests/fuzz/findings/sample_period_below_time_resolution.xml";
  const std::string expected = file +
                               ":10:5: error: block 'z': sample period 1e-20 s is below "
                               "the time resolution at the run's times, 2.22e-13 s at "
                               "t = 1.001 (1000 units in the last place)";
  const CliResult validate = Cli({"validate", file});
  EXPECT_EQ(validate.code, 1);
  EXPECT_NE(validate.err.find(expected), std::string::npos) << validate.err;
  test_support::ScratchDir dir;
  const CliResult run = Cli({"run", file, "-o", dir.path()});
  EXPECT_EQ(run.code, 1);
  EXPECT_NE(run.err.find(expected), std::string::npos) << run.err;
  EXPECT_TRUE(FilesUnder(dir.path()).empty());
}

}  // namespace
}  // namespace blocksim
