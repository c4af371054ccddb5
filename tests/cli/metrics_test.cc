// metrics.json of tests/cli/data/ramp_integral.xml, whose values follow by hand:
// x' = 2, x(0) = 0 on [0, 1] s gives x = 2t, and ITAE = int_0^1 t |2 - 2t| dt = 1/3.

#include <gtest/gtest.h>

#include <cstdio>
#include <nlohmann/json.hpp>

#include "apps/version.h"
#include "core/base/hash64.h"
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
  for (const char* key : {"diagram", "file", "content_hash", "blocksim_version", "status", "seed",
                          "seeds", "overrides", "run", "indices", "index_units", "signals"}) {
    EXPECT_TRUE(metrics.contains(key)) << key;
  }
  EXPECT_EQ(metrics["status"], "ok");
  for (const char* key : {"error", "time_reached", "kept", "stale"}) {
    EXPECT_FALSE(metrics.contains(key)) << key;
  }
  for (const char* key :
       {"solver", "start", "stop", "step", "output_step", "event_tolerance", "end_time", "steps",
        "rejected_steps", "events", "derivative_evaluations", "wall_seconds"}) {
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

TEST_F(MetricsTest, RecordsEveryOverrideAsGiven) {
  const nlohmann::json overrides = RunRamp({"--set", "level=3", "--set", "level=4", "--stop", "0.5",
                                            "--solver", "euler", "--seed", "7"})["overrides"];
  EXPECT_EQ(overrides,
            nlohmann::json::parse(
                R"({"set": {"level": "4"}, "solver": "euler", "stop": 0.5, "seed": 7})"));
  EXPECT_EQ(RunRamp()["overrides"], nlohmann::json::parse(R"({"set": {}})"));
}

// The tolerances given replace the diagram's: the run's settings show them.
TEST_F(MetricsTest, ToleranceOverridesReachTheRun) {
  const nlohmann::json metrics =
      RunRamp({"--solver", "dopri5", "--rtol", "1e-3", "--atol", "1e-5"});
  EXPECT_EQ(
      metrics["overrides"],
      nlohmann::json::parse(R"({"set": {}, "solver": "dopri5", "rtol": 1e-3, "atol": 1e-5})"));
  EXPECT_EQ(metrics["run"]["rtol"], 1e-3);
  EXPECT_EQ(metrics["run"]["atol"], 1e-5);
}

TEST_F(MetricsTest, TheContentHashIsThatOfTheFilesBytes) {
  char expected[32];
  std::snprintf(expected, sizeof expected, "fnv1a64:%016llx",
                static_cast<unsigned long long>(
                    Fnv1a64(test_support::ReadFile(DataFile("ramp_integral.xml")))));
  EXPECT_EQ(RunRamp()["content_hash"], expected);
}

TEST_F(MetricsTest, UnitsOfSignalsAndIndices) {
  ASSERT_EQ(Cli({"run", DataFile("clock_units.xml"), "-o", dir_.path(), "-q"}).code, kExitOk);
  const auto metrics =
      nlohmann::json::parse(test_support::ReadFile(dir_.path() + "/clock_units/metrics.json"));
  EXPECT_EQ(metrics["signals"]["t_clock"]["unit"], "s");
  EXPECT_EQ(metrics["signals"]["c"]["unit"], "");
  EXPECT_EQ(metrics["index_units"], nlohmann::json::parse(R"({"itae": ""})"));
}

TEST_F(MetricsTest, RecordsTheSeedOfEveryRandomBlock) {
  // noisy_lag.xml seeds its noise through the parameter noise_seed (1, or --set).
  const auto seeds = [&](const std::vector<std::string>& extra) {
    std::vector<std::string> args = {"run", DataFile("noisy_lag.xml"), "-o", dir_.path(), "-q"};
    args.insert(args.end(), extra.begin(), extra.end());
    EXPECT_EQ(Cli(args).code, kExitOk);
    return nlohmann::json::parse(
        test_support::ReadFile(dir_.path() + "/noisy_lag/metrics.json"))["seeds"];
  };
  EXPECT_EQ(seeds({}), nlohmann::json::parse(R"({"noise.seed": 1})"));
  EXPECT_EQ(seeds({"--set", "noise_seed=9"}), nlohmann::json::parse(R"({"noise.seed": 9})"));
}

}  // namespace
}  // namespace blocksim
