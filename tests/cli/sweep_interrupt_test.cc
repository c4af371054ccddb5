// A sweep of the blocksim executable stopped by SIGINT or SIGTERM: it finishes the runs in
// flight, writes those that finished, marked as interrupted, and exits as a shell expects of a
// process ended by the signal (128 + its number).

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <nlohmann/json.hpp>
#include <thread>

#include "tests/cli/child_process.h"
#include "tests/cli/cli_fixture.h"

namespace blocksim {
namespace {

// 20 s of a lag at 1 ms steps, some tens of milliseconds a run, and 500 runs of it.
constexpr char kSlowLag[] = R"(<diagram name="slow_lag">
  <simulation solver="rk4" stop="200" step="0.001"/>
  <blocks>
    <block name="noise" type="GaussianNoise" variance="0.01" period="0.01"/>
    <block name="lag" type="TransferFunction" numerator="1" denominator="0.1 1"/>
  </blocks>
  <connections>
    <connect from="noise.y" to="lag.u"/>
  </connections>
  <log>
    <signal port="lag.y" as="x"/>
  </log>
</diagram>)";
constexpr char kSlowStudy[] = R"(<study name="slow" diagram="slow_lag.xml">
  <seeds count="500"/>
</study>)";

class SweepInterruptTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_.Write("slow_lag.xml", kSlowLag);
    study_ = dir_.Write("slow.xml", kSlowStudy);
  }

  // Runs `blocksim args...`, sends it `signal` after a second (long after it has installed its
  // handlers, long before 500 runs are done), and returns its exit code.
  int RunAndSignal(const std::vector<std::string>& args, int signal) {
    BlocksimProcess sweep(args, dir_.path() + "/stdout", dir_.path() + "/stderr");
    std::this_thread::sleep_for(std::chrono::seconds(1));
    sweep.Signal(signal);
    const int code = sweep.Wait();
    err_ = test_support::ReadFile(dir_.path() + "/stderr");
    return code;
  }

  size_t Rows(const std::string& runs_csv) const {
    const std::string text = test_support::ReadFile(dir_.path() + "/" + runs_csv);
    return std::count(text.begin(), text.end(), '\n') - 1;  // less the header
  }

  nlohmann::json Json(const std::string& file) const {
    return nlohmann::json::parse(test_support::ReadFile(dir_.path() + "/" + file));
  }

  test_support::ScratchDir dir_;
  std::string study_;
  std::string err_;
};

TEST_F(SweepInterruptTest, SigintWritesTheFinishedRunsMarkedInterrupted) {
  EXPECT_EQ(RunAndSignal({"sweep", study_, "-j", "1", "-o", dir_.path() + "/o"}, SIGINT), 130);
  const nlohmann::json summary = Json("o/slow/summary.json");
  EXPECT_EQ(summary["interrupted"], true);
  EXPECT_EQ(summary["runs"], 500);
  const int completed = summary["completed"];
  EXPECT_GT(completed, 0);
  EXPECT_LT(completed, 500);
  EXPECT_EQ(Rows("o/slow/runs.csv"), static_cast<size_t>(completed));
  EXPECT_EQ(summary["indices"], nlohmann::json::object());  // the diagram has none
  EXPECT_NE(err_.find("blocksim: interrupted by SIGINT: wrote the " + std::to_string(completed) +
                      " of 500 runs that finished"),
            std::string::npos)
      << err_;
}

TEST_F(SweepInterruptTest, SigtermLeavesAShardThatMergeRefuses) {
  EXPECT_EQ(RunAndSignal({"sweep", study_, "--shard", "0/2", "-j", "2", "-o", dir_.path() + "/o"},
                         SIGTERM),
            143);
  const nlohmann::json shard = Json("o/slow/shard-0-of-2/shard.json");
  EXPECT_EQ(shard["interrupted"], true);
  const int completed = shard["completed"];
  EXPECT_GT(completed, 0);
  EXPECT_LT(completed, 250);
  EXPECT_EQ(Rows("o/slow/shard-0-of-2/runs.csv"), static_cast<size_t>(completed));
  const CliResult merge = Cli({"merge", dir_.path() + "/o/slow/shard-0-of-2", "-o", dir_.path()});
  EXPECT_EQ(merge.code, kExitFailure);
  EXPECT_NE(merge.err.find("shard 0 of 2 is incomplete: " + std::to_string(completed) +
                           " of its 250 runs finished; run it again with --shard 0/2"),
            std::string::npos)
      << merge.err;
}

}  // namespace
}  // namespace blocksim
