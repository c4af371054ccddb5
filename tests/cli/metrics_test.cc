// metrics.json of tests/cli/data/ramp_integral.xml, whose values follow by hand:
// x' = 2, x(0) = 0 on [0, 1] s gives x = 2t, and ITAE = int_0^1 t |2 - 2t| dt = 1/3.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "apps/version.h"
#include "tests/cli/cli_fixture.h"

namespace blocksim {
namespace {

class MetricsTest : public ::testing::Test {
 protected:
  nlohmann::json RunRamp(std::vector<std::string> extra = {}) {
    std::vector<std::string> args = {"run", DataFile("ramp_integral.xml"), "-o", dir_.path(), "-q"};
    args.insert(args.end(), extra.begin(), extra.end());
    const CliResult result = Cli(args);
    EXPECT_EQ(result.code, kExitOk) << result.err;
    return nlohmann::json::parse(
        test_support::ReadFile(dir_.path() + "/ramp_integral/metrics.json"));
  }
  test_support::ScratchDir dir_;
};

TEST_F(MetricsTest, HasTheDocumentedKeys) {
  const nlohmann::json metrics = RunRamp();
  for (const char* key :
       {"diagram", "file", "blocksim_version", "seed", "run", "indices", "signals"}) {
    EXPECT_TRUE(metrics.contains(key)) << key;
  }
  EXPECT_FALSE(metrics.contains("error"));
  for (const char* key : {"solver", "start", "stop", "step", "end_time", "steps", "rejected_steps",
                          "events", "derivative_evaluations", "wall_seconds"}) {
    EXPECT_TRUE(metrics["run"].contains(key)) << key;
  }
  EXPECT_EQ(metrics["diagram"], "ramp_integral");
  EXPECT_EQ(metrics["file"], DataFile("ramp_integral.xml"));
  EXPECT_EQ(metrics["blocksim_version"], kBlocksimVersion);
  EXPECT_EQ(metrics["run"]["solver"], "rk4");
  EXPECT_EQ(metrics["run"]["stop"], 1.0);
  EXPECT_EQ(metrics["run"]["step"], 0.01);
  EXPECT_DOUBLE_EQ(metrics["run"]["end_time"].get<double>(), 1.0);
  EXPECT_EQ(metrics["run"]["rejected_steps"], 0);  // a fixed-step solver rejects nothing
  // 100 steps of 0.01 s; RK4 evaluates the derivatives 4 times per step.
  EXPECT_GE(metrics["run"]["steps"].get<long>(), 100);
  EXPECT_GE(metrics["run"]["derivative_evaluations"].get<long>(),
            4 * metrics["run"]["steps"].get<long>());
  EXPECT_GE(metrics["run"]["wall_seconds"].get<double>(), 0.0);
}

TEST_F(MetricsTest, SignalExtremesAndTheirTimes) {
  const nlohmann::json x = RunRamp()["signals"]["x"];
  EXPECT_EQ(x["min"], 0.0);
  EXPECT_EQ(x["min_time"], 0.0);
  EXPECT_NEAR(x["max"].get<double>(), 2.0, 1e-12);
  EXPECT_NEAR(x["max_time"].get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(x["final"].get<double>(), 2.0, 1e-12);
  // A constant signal reaches its extremes first at t = 0.
  const nlohmann::json r = RunRamp()["signals"]["r"];
  EXPECT_EQ(r["min"], 2.0);
  EXPECT_EQ(r["max"], 2.0);
  EXPECT_EQ(r["max_time"], 0.0);
}

TEST_F(MetricsTest, IndexBlocksReportTheirFinalValue) {
  const nlohmann::json indices = RunRamp()["indices"];
  ASSERT_EQ(indices.size(), 1u) << indices.dump();
  // The integrand t |2 - 2t| is quadratic on [0, 1], so RK4 integrates it exactly.
  EXPECT_NEAR(indices["itae"].get<double>(), 1.0 / 3.0, 1e-12);
  // --set level=4: ITAE = int_0^1 t |4 - 4t| dt = 2/3.
  EXPECT_NEAR(RunRamp({"--set", "level=4"})["indices"]["itae"].get<double>(), 2.0 / 3.0, 1e-12);
}

TEST_F(MetricsTest, RecordsTheSeed) { EXPECT_EQ(RunRamp({"--seed", "12345"})["seed"], 12345); }

}  // namespace
}  // namespace blocksim
