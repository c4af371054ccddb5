// A run's size is known before it starts (core/run_limits.h): run, sweep and validate refuse one
// above --max-steps or --max-log-rows with the numbers and the flag, before writing anything.

#include "core/run_limits.h"

#include <gtest/gtest.h>

#include "tests/cli/cli_fixture.h"

namespace blocksim {
namespace {

// x' = 1 on rk4, with the <simulation> attributes `simulation`.
std::string Lag(const std::string& simulation) {
  return R"(<diagram name="limits">
  <simulation solver="rk4" )" +
         simulation + R"(/>
  <blocks>
    <block name="one" type="Constant" value="1"/>
    <block name="x" type="Integrator"/>
  </blocks>
  <connections><connect from="one.y" to="x.u"/></connections>
  <log><signal port="x.y" as="x"/></log>
</diagram>
)";
}

class RunLimitsTest : public ::testing::Test {
 protected:
  std::string Out() const { return dir_.path() + "/out"; }
  test_support::ScratchDir dir_;
};

TEST(PlannedRunSize, CountsTheGrids) {
  // Fig. 4: (10 - 0) / 1e-4 = 1e5 steps (10 / 1e-4 is 100000.00000000001 in doubles), and
  // 10 / 1e-3 + 1 = 10001 rows, t = 0 included.
  SimulatorConfig config{.solver = "rk4", .stop = 10, .step = 1e-4, .output_step = 1e-3};
  EXPECT_EQ(PlannedRunSize(config).steps, 1e5);
  EXPECT_EQ(PlannedRunSize(config).log_rows, 10001);
  // Without an output grid a row per step: (3 - 1) / 0.5 + 1 = 5; a partial last step counts.
  config = {.solver = "euler", .start = 1, .stop = 3.2, .step = 0.5};
  EXPECT_EQ(PlannedRunSize(config).steps, 5);
  EXPECT_EQ(PlannedRunSize(config).log_rows, 6);
  // An adaptive solver chooses its steps: only its output grid is known.
  config = {.solver = "dopri5", .stop = 20, .output_step = 0.01};
  EXPECT_EQ(PlannedRunSize(config).steps, 0);
  EXPECT_EQ(PlannedRunSize(config).log_rows, 2001);
}

TEST(PlannedRunSize, ThePapersRunsHaveRoomUnderTheDefaults) {
  const RunLimits limits;
  const RunSize fig4 = PlannedRunSize({.solver = "rk4", .stop = 10, .step = 1e-4});
  EXPECT_GE(limits.max_steps, 1000 * fig4.steps);
  EXPECT_GE(limits.max_log_rows, 1000 * 1e4);
}

TEST_F(RunLimitsTest, RunRefusesTooManyStepsBeforeWritingAnything) {
  const std::string diagram = dir_.Write("d.xml", Lag(R"(stop="1e12" step="1e-4")"));
  const CliResult result = Cli({"run", diagram, "-o", Out()});
  EXPECT_EQ(result.code, kExitFailure);
  EXPECT_EQ(result.err, diagram +
                            ":2:3: error: the run would take 1e+16 fixed steps, (stop 1e+12 - "
                            "start 0) / step 1e-04, above the limit of 1e+08 (raise it with "
                            "--max-steps)\n");
  EXPECT_FALSE(std::filesystem::exists(Out()));
}

TEST_F(RunLimitsTest, RunRefusesTooManyLogRows) {
  const std::string diagram = dir_.Write("d.xml", Lag(R"(stop="1e3" step="1" output-step="1e-6")"));
  const CliResult result = Cli({"run", diagram, "-o", Out()});
  EXPECT_EQ(result.code, kExitFailure);
  EXPECT_NE(result.err.find(diagram + ":2:3: error: the run would log 1000000001 rows per signal, "
                                      "(stop 1000 - start 0) / output-step 1e-06 + 1, above the "
                                      "limit of 1e+07 (raise it with --max-log-rows)"),
            std::string::npos)
      << result.err;
  EXPECT_FALSE(std::filesystem::exists(Out()));
}

TEST_F(RunLimitsTest, TheFlagsRaiseAndLowerTheLimits) {
  // 1 / 0.01 = 100 steps, 101 rows.
  const std::string diagram = dir_.Write("d.xml", Lag(R"(stop="1" step="0.01")"));
  const CliResult steps = Cli({"run", diagram, "-o", Out(), "--max-steps", "99"});
  EXPECT_EQ(steps.code, kExitFailure);
  EXPECT_NE(steps.err.find("100 fixed steps"), std::string::npos) << steps.err;
  const CliResult rows = Cli({"run", diagram, "-o", Out(), "--max-log-rows", "100"});
  EXPECT_EQ(rows.code, kExitFailure);
  EXPECT_NE(rows.err.find("101 rows per signal, (stop 1 - start 0) / step 0.01 + 1 (without "
                          "output-step, a row per step)"),
            std::string::npos)
      << rows.err;
  EXPECT_FALSE(std::filesystem::exists(Out()));
  EXPECT_EQ(
      Cli({"run", diagram, "-o", Out(), "-q", "--max-steps", "100", "--max-log-rows", "101"}).code,
      kExitOk);
  // --stop goes through the same check.
  const CliResult stop = Cli({"run", diagram, "-o", Out(), "--stop", "2", "--max-steps", "100"});
  EXPECT_EQ(stop.code, kExitFailure);
  EXPECT_NE(stop.err.find("200 fixed steps"), std::string::npos) << stop.err;
}

TEST_F(RunLimitsTest, ValidateChecksTheLimitsRunWill) {
  // 2e4 / 1e-4 = 2e8 steps, twice the default limit.
  const std::string diagram = dir_.Write("d.xml", Lag(R"(stop="2e4" step="1e-4" output-step="1")"));
  const CliResult result = Cli({"validate", diagram});
  EXPECT_EQ(result.code, kExitFailure);
  EXPECT_NE(result.err.find("2e+08 fixed steps"), std::string::npos) << result.err;
  EXPECT_EQ(Cli({"validate", diagram, "--max-steps", "2e8"}).code, kExitOk);
}

TEST_F(RunLimitsTest, SweepChecksTheDiagramAndEachRun) {
  // stop = T: 1 / 0.01 = 100 steps for the diagram as written, 200 for the run with T = 2.
  std::string lag = Lag(R"(stop="T" step="0.01")");
  lag.insert(lag.find("  <simulation"),
             "  <parameters><parameter name=\"T\" value=\"1\"/></parameters>\n");
  dir_.Write("d.xml", lag);
  const std::string study = dir_.Write("s.xml", R"(<study name="s" diagram="d.xml">
  <grid><parameter name="T" values="1 2"/></grid>
</study>)");
  const CliResult whole = Cli({"sweep", study, "-o", Out(), "-q", "--max-steps", "99"});
  EXPECT_EQ(whole.code, kExitFailure);
  EXPECT_NE(whole.err.find("the run would take 100 fixed steps"), std::string::npos) << whole.err;
  EXPECT_FALSE(std::filesystem::exists(Out()));

  const CliResult one = Cli({"sweep", study, "-o", Out(), "-q", "--max-steps", "150"});
  EXPECT_EQ(one.code, kExitFailure);
  const std::string runs = test_support::ReadFile(Out() + "/s/runs.csv");
  EXPECT_NE(runs.find("the run would take 200 fixed steps"), std::string::npos) << runs;
}

TEST_F(RunLimitsTest, UsageErrors) {
  const std::string diagram = dir_.Write("d.xml", Lag(R"(stop="1" step="0.01")"));
  for (const char* bad : {"0", "-5", "abc", "inf"}) {
    const CliResult result = Cli({"run", diagram, "--max-steps", bad});
    EXPECT_EQ(result.code, kExitUsage) << bad;
    EXPECT_NE(result.err.find(std::string("expected a positive number, got '") + bad + "'"),
              std::string::npos)
        << result.err;
  }
}

}  // namespace
}  // namespace blocksim
