// `blocksim run --step-profile` on tests/cli/data/sign_of_clock.xml (y = Sign(t - 0.5), dopri5):
// the one located event against the Sign at t = 0.5, totals equal to the run's, and the figure.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "tests/cli/cli_fixture.h"

namespace blocksim {
namespace {

class StepProfileCliTest : public ::testing::Test {
 protected:
  nlohmann::json Run(std::vector<std::string> extra) {
    std::vector<std::string> args = {"run", DataFile("sign_of_clock.xml"), "-o", dir_.path(), "-q"};
    args.insert(args.end(), extra.begin(), extra.end());
    const CliResult result = Cli(args);
    EXPECT_EQ(result.code, 0) << result.err;
    return nlohmann::json::parse(
        test_support::ReadFile(dir_.path() + "/sign_of_clock/metrics.json"));
  }
  test_support::ScratchDir dir_;
};

TEST_F(StepProfileCliTest, ReportsTheEventTheTotalsAndTheLimitingState) {
  const nlohmann::json metrics = Run({"--step-profile"});
  const nlohmann::json& profile = metrics["step_profile"];
  EXPECT_EQ(profile["steps"], metrics["run"]["steps"]);
  EXPECT_EQ(profile["rejected_steps"], metrics["run"]["rejected_steps"]);
  EXPECT_EQ(profile["events"], 1);
  const nlohmann::json& sign = profile["events_by_block"]["sign"];
  EXPECT_EQ(sign["count"], 1);
  EXPECT_NEAR(sign["first"].get<double>(), 0.5, 1e-10);
  // The integral is the only state, so it limits every step.
  ASSERT_EQ(profile["limiting_states"].size(), 1u);
  EXPECT_EQ(profile["limiting_states"][0]["state"], "block 'area' state 'x1'");
  EXPECT_EQ(profile["limiting_states"][0]["steps"], profile["steps"]);
  // The table's rows tile [0, 1] and count every step and event once; the event, located at the
  // right end of its bracket just after t = 0.5, is in row 25, (0.5, 0.52].
  const nlohmann::json& rows = profile["table"]["rows"];
  ASSERT_EQ(rows.size(), 50u);
  long steps = 0, events = 0;
  for (const nlohmann::json& row : rows) {
    steps += row[2].get<long>();
    events += row[4].get<long>();
  }
  EXPECT_EQ(steps, profile["steps"].get<long>());
  EXPECT_EQ(events, 1);
  EXPECT_EQ(rows[0][0], 0.0);
  EXPECT_EQ(rows[49][1], 1.0);
  EXPECT_EQ(rows[25][4], 1) << rows.dump();
  EXPECT_TRUE(std::filesystem::exists(dir_.path() + "/sign_of_clock/step_profile.png"));
}

TEST_F(StepProfileCliTest, NothingWithoutTheFlag) {
  const nlohmann::json metrics = Run({});
  EXPECT_FALSE(metrics.contains("step_profile"));
  EXPECT_FALSE(std::filesystem::exists(dir_.path() + "/sign_of_clock/step_profile.png"));
}

}  // namespace
}  // namespace blocksim
