// A `blocksim run` that does not finish: stopped by SIGINT or SIGTERM (the executable, signalled
// while it simulates), by --timeout, or refused because another run holds its folder. Each
// leaves a marked partial result and no temporary file, and deletes nothing.

#include <gtest/gtest.h>

#include <csignal>
#include <nlohmann/json.hpp>

#include "apps/run_command.h"
#include "tests/cli/child_process.h"
#include "tests/cli/cli_fixture.h"

namespace blocksim {
namespace {

// x' = 1 over 1e4 s at 1 ms steps: 1e7 steps, seconds of work, far more than any test waits
// for; logged every 10 s. x = t, so the last logged x equals the last logged time.
constexpr char kLongRamp[] = R"(<diagram name="long_ramp">
  <simulation solver="rk4" stop="1e4" step="0.001" output-step="10"/>
  <blocks>
    <block name="one" type="Constant" value="1"/>
    <block name="x" type="Integrator"/>
  </blocks>
  <connections>
    <connect from="one.y" to="x.u"/>
  </connections>
  <log>
    <signal port="x.y" as="x"/>
  </log>
  <figure file="x.png">
    <axes><line signal="x"/></axes>
  </figure>
</diagram>)";

class RunInterruptTest : public ::testing::Test {
 protected:
  void SetUp() override {
    diagram_ = dir_.Write("long_ramp.xml", kLongRamp);
    // An earlier run's figure: the partial run must neither delete it nor leave it unmarked.
    dir_.Write("out/long_ramp/x.png", "earlier");
  }
  std::string Folder() const { return dir_.path() + "/out/long_ramp"; }
  std::string Lock() const { return Folder() + "/.blocksim-run.lock"; }
  nlohmann::json Metrics() const {
    return nlohmann::json::parse(test_support::ReadFile(Folder() + "/metrics.json"));
  }

  // Starts the long run and waits until it simulates (it holds the folder's lock from then on).
  std::unique_ptr<BlocksimProcess> StartLongRun() {
    auto run = std::make_unique<BlocksimProcess>(
        std::vector<std::string>{"run", diagram_, "-o", dir_.path() + "/out"},
        dir_.path() + "/stdout", dir_.path() + "/stderr");
    EXPECT_TRUE(BlocksimProcess::AwaitFile(Lock(), 30))
        << test_support::ReadFile(dir_.path() + "/stderr");
    return run;
  }

  // What every run that stopped part-way leaves: the partial signals (x = t), a metrics.json
  // that says so, the earlier figure untouched and listed as stale, no temporary or lock file.
  void ExpectMarkedPartialResult(const std::string& status) const {
    const nlohmann::json metrics = Metrics();
    EXPECT_EQ(metrics["status"], status);
    const double reached = metrics["time_reached"].get<double>();
    EXPECT_GT(reached, 0);
    EXPECT_LT(reached, 1e4);
    EXPECT_EQ(metrics["kept"], nlohmann::json({"signals.csv", "metrics.json"}));
    EXPECT_EQ(metrics["stale"], nlohmann::json({"x.png"}));
    EXPECT_EQ(test_support::ReadFile(Folder() + "/x.png"), "earlier");
    const double last_time = metrics["signals"]["x"]["max_time"].get<double>();
    EXPECT_NEAR(metrics["signals"]["x"]["final"].get<double>(), last_time, 1e-6 * last_time);
    EXPECT_EQ(FilesUnder(Folder()),
              (std::vector<std::string>{"metrics.json", "signals.csv", "x.png"}));
  }

  test_support::ScratchDir dir_;
  std::string diagram_;
};

TEST_F(RunInterruptTest, SigintWritesAMarkedPartialResultAndExits130) {
  auto run = StartLongRun();
  run->Signal(SIGINT);
  EXPECT_EQ(run->Wait(), 130);
  ExpectMarkedPartialResult("interrupted");
  EXPECT_NE(Metrics()["error"].get<std::string>().find("interrupted by SIGINT at t = "),
            std::string::npos);
  EXPECT_NE(
      test_support::ReadFile(dir_.path() + "/stderr").find("error: interrupted by SIGINT at t = "),
      std::string::npos);
}

TEST_F(RunInterruptTest, SigtermWritesAMarkedPartialResultAndExits143) {
  auto run = StartLongRun();
  run->Signal(SIGTERM);
  EXPECT_EQ(run->Wait(), 143);
  ExpectMarkedPartialResult("interrupted");
  EXPECT_NE(Metrics()["error"].get<std::string>().find("SIGTERM"), std::string::npos);
}

TEST_F(RunInterruptTest, ASecondRunIntoTheSameFolderIsRefusedAndWritesNothing) {
  auto first = StartLongRun();
  const CliResult second = Cli({"run", diagram_, "-o", dir_.path() + "/out"});
  EXPECT_EQ(second.code, kExitFailure);
  EXPECT_NE(second.err.find(Folder() + ": error: another blocksim run is writing into this folder"),
            std::string::npos)
      << second.err;
  EXPECT_FALSE(std::filesystem::exists(Folder() + "/metrics.json"));  // the first is not done
  first->Signal(SIGTERM);
  EXPECT_EQ(first->Wait(), 143);
  ExpectMarkedPartialResult("interrupted");
}

TEST_F(RunInterruptTest, TimeoutEndsTheRunWithAPartialResult) {
  const CliResult result = Cli({"run", diagram_, "-o", dir_.path() + "/out", "--timeout", "0.1"});
  EXPECT_EQ(result.code, kExitTimeout);
  EXPECT_NE(result.err.find("long_ramp.xml: error: stopped by --timeout after 0.1 s at t = "),
            std::string::npos)
      << result.err;
  ExpectMarkedPartialResult("timeout");
}

}  // namespace
}  // namespace blocksim
