// What `blocksim sweep` and `blocksim run --study --index` leave on disk: the same bytes on one
// thread as on two, a failed run recorded beside the runs that finished, a run alone equal to
// its row, one sweep at a time into a folder, and the paper's Figure 4 swept once as a smoke
// test.

#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "apps/csv_text.h"
#include "apps/folder_lock.h"
#include "core/base/numbers.h"
#include "core/loader/study_parser.h"
#include "core/study/study_runs.h"
#include "tests/cli/cli_fixture.h"

namespace blocksim {
namespace {

class SweepTest : public ::testing::Test {
 protected:
  std::string Out(const std::string& name) const { return dir_.path() + "/" + name; }
  test_support::ScratchDir dir_;
};

// The fields of every line of runs.csv, the header first.
std::vector<std::vector<std::string>> Rows(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  for (CsvRecord& record : ParseCsvRecords(test_support::ReadFile(path), path)) {
    rows.push_back(std::move(record.fields));
  }
  return rows;
}

nlohmann::json ReadJson(const std::string& path) {
  return nlohmann::json::parse(test_support::ReadFile(path));
}

TEST_F(SweepTest, OneThreadAndTwoWriteTheSameBytes) {
  const CliResult one = Cli({"sweep", DataFile("lag_sweep.xml"), "-j", "1", "-o", Out("j1")});
  ASSERT_EQ(one.code, kExitOk) << one.err;
  EXPECT_EQ(one.out.rfind("lag_sweep: 7 runs, 0 failed -> " + Out("j1") + "/lag_sweep/\n", 0), 0u)
      << one.out;
  EXPECT_NE(one.out.find("\nwall time "), std::string::npos) << one.out;
  ASSERT_EQ(Cli({"sweep", DataFile("lag_sweep.xml"), "-j", "2", "-o", Out("j2"), "-q"}).code,
            kExitOk);

  const std::vector<std::string> files = FilesUnder(Out("j1/lag_sweep"));
  EXPECT_EQ(files,
            (std::vector<std::string>{"figures/ise_histogram.png", "figures/x_envelope.png",
                                      "runs.csv", "signals/run-0.csv", "signals/run-1.csv",
                                      "signals/run-2.csv", "signals/run-3.csv", "signals/run-4.csv",
                                      "signals/run-5.csv", "signals/run-6.csv", "summary.json"}));
  EXPECT_EQ(files, FilesUnder(Out("j2/lag_sweep")));
  for (const std::string& file : files) {
    EXPECT_TRUE(test_support::ReadFile(Out("j1/lag_sweep/" + file)) ==
                test_support::ReadFile(Out("j2/lag_sweep/" + file)))
        << file;
  }
  const auto rows = Rows(Out("j1/lag_sweep/runs.csv"));
  ASSERT_EQ(rows.size(), 8u);
  EXPECT_EQ(rows[0],
            (std::vector<std::string>{"index", "status", "omega0", "noise_seed", "ise", "error"}));
  for (int k = 0; k < 7; ++k) {
    EXPECT_EQ(rows[k + 1][0], std::to_string(k));
    EXPECT_EQ(rows[k + 1][1], "ok");
  }
  // Decimated by 10: 100 steps of 1 ms logged, every 10th kept, the first included.
  const std::string signals = test_support::ReadFile(Out("j1/lag_sweep/signals/run-4.csv"));
  EXPECT_EQ(signals.rfind("time,x\n0,0\n0.01,", 0), 0u) << signals;
  EXPECT_EQ(std::count(signals.begin(), signals.end(), '\n'), 1 + 11);
}

TEST_F(SweepTest, AFailedRunIsRecordedAndTheOthersComplete) {
  const CliResult result = Cli({"sweep", DataFile("lag_failing.xml"), "-o", Out("o")});
  EXPECT_EQ(result.code, kExitFailure);
  EXPECT_NE(result.err.find("1 of 3 runs failed; the first, run 1: "), std::string::npos)
      << result.err;
  const auto rows = Rows(Out("o/lag_failing/runs.csv"));
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"index", "status", "variance", "ise", "error"}));
  EXPECT_EQ(rows[1][1], "ok");
  EXPECT_EQ(rows[3][1], "ok");
  EXPECT_EQ(rows[1][4], "");
  EXPECT_EQ(rows[2], (std::vector<std::string>{
                         "1", "failed", "-1", "nan",
                         DataFile("noisy_lag.xml") +
                             ":13:5: error: block 'noise': parameter 'variance' of GaussianNoise "
                             "must be non-negative and finite, got -1"}));
  // The error is quoted in the file: it has a comma.
  EXPECT_NE(test_support::ReadFile(Out("o/lag_failing/runs.csv")).find("\n1,failed,-1,nan,\""),
            std::string::npos);
  EXPECT_EQ(FilesUnder(Out("o/lag_failing/signals")),
            (std::vector<std::string>{"run-0.csv", "run-2.csv"}));
  const nlohmann::json summary = ReadJson(Out("o/lag_failing/summary.json"));
  EXPECT_EQ(summary["runs"], 3);
  EXPECT_EQ(summary["completed"], 3);
  EXPECT_EQ(summary["failures"], 1);
  EXPECT_EQ(summary["indices"]["ise"]["count"], 2);
}

TEST_F(SweepTest, ARunAloneEqualsItsRow) {
  ASSERT_EQ(Cli({"sweep", DataFile("lag_sweep.xml"), "-o", Out("sweep"), "-q"}).code, kExitOk);
  const auto rows = Rows(Out("sweep/lag_sweep/runs.csv"));
  for (const int k : {0, 5}) {
    const CliResult run = Cli({"run", "--study", DataFile("lag_sweep.xml"), "--index",
                               std::to_string(k), "-o", Out("run" + std::to_string(k))});
    ASSERT_EQ(run.code, kExitOk) << run.err;
    EXPECT_EQ(run.out.rfind("noisy_lag: 100 steps", 0), 0u) << run.out;
    const nlohmann::json metrics =
        ReadJson(Out("run" + std::to_string(k) + "/noisy_lag/metrics.json"));
    // The row's text is the shortest that reads back to the double: equal doubles, equal text.
    const double ise = metrics["indices"]["ise"];
    EXPECT_EQ(*ParseNumber(rows[k + 1][4]), ise) << k;
  }
  // And the runs differ: each has its own omega0 and noise.
  EXPECT_NE(rows[1][4], rows[6][4]);
}

// Replicates of the run seed (a <seeds> without parameters): each run's seed reaches the noise
// source, whose seed the diagram leaves to the run seed, as --seed would.
TEST_F(SweepTest, RunSeedsReachTheirRuns) {
  dir_.Write("noise.xml", R"(<diagram name="noise">
  <simulation solver="rk4" stop="0.1" step="0.001"/>
  <blocks>
    <block name="zero" type="Constant" value="0"/>
    <block name="noise" type="GaussianNoise" variance="1" period="0.01"/>
    <block name="energy" type="Ise"/>
  </blocks>
  <connections>
    <connect from="noise.y" to="energy.r"/>
    <connect from="zero.y" to="energy.y"/>
  </connections>
</diagram>)");
  const std::string study = dir_.Write("seeds.xml", R"(<study diagram="noise.xml" seed="4">
  <seeds count="3"/>
</study>)");
  ASSERT_EQ(Cli({"sweep", study, "-o", Out("o"), "-q"}).code, kExitOk);
  const auto rows = Rows(Out("o/seeds/runs.csv"));
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"index", "status", "run_seed", "energy", "error"}));
  EXPECT_NE(rows[1][3], rows[2][3]);
  EXPECT_NE(rows[2][3], rows[3][3]);
  ASSERT_EQ(Cli({"run", "--study", study, "--index", "2", "-o", Out("alone"), "-q"}).code, kExitOk);
  ASSERT_EQ(Cli({"run", Out("noise.xml"), "--seed", rows[3][2], "-o", Out("seeded"), "-q"}).code,
            kExitOk);
  for (const std::string run : {"alone", "seeded"}) {
    const double energy = ReadJson(Out(run + "/noise/metrics.json"))["indices"]["energy"];
    EXPECT_EQ(*ParseNumber(rows[3][3]), energy) << run;
  }
}

TEST_F(SweepTest, ASetGivenWithARunStillWins) {
  const RunPoint point =
      StudyRun(ParseStudy(XmlSource::Read(DataFile("lag_sweep.xml"))).definition, 2);
  ASSERT_EQ(point.seeds.size(), 1u);
  ASSERT_EQ(
      Cli({"run", "--study", DataFile("lag_sweep.xml"), "--index", "2", "-o", Out("a"), "-q"}).code,
      kExitOk);
  ASSERT_EQ(Cli({"run", "--study", DataFile("lag_sweep.xml"), "--index", "2", "--set", "omega0=5",
                 "-o", Out("b"), "-q"})
                .code,
            kExitOk);
  ASSERT_EQ(Cli({"run", DataFile("noisy_lag.xml"), "--set", "omega0=5", "--set",
                 "noise_seed=" + std::to_string(point.seeds[0].second), "-o", Out("c"), "-q"})
                .code,
            kExitOk);
  EXPECT_FALSE(test_support::ReadFile(Out("a/noisy_lag/signals.csv")) ==
               test_support::ReadFile(Out("b/noisy_lag/signals.csv")));
  EXPECT_TRUE(test_support::ReadFile(Out("b/noisy_lag/signals.csv")) ==
              test_support::ReadFile(Out("c/noisy_lag/signals.csv")));
}

TEST_F(SweepTest, AFolderLockedByAnotherSweepIsRefused) {
  const std::string folder = Out("o") + "/lag_sweep";
  std::filesystem::create_directories(folder);
  const FolderLock other(folder);
  const CliResult result = Cli({"sweep", DataFile("lag_sweep.xml"), "-o", Out("o"), "-q"});
  EXPECT_EQ(result.code, kExitFailure);
  EXPECT_NE(result.err.find(folder + ": error: another blocksim run is writing into this folder"),
            std::string::npos)
      << result.err;
  EXPECT_EQ(FilesUnder(Out("o")),
            (std::vector<std::string>{std::string("lag_sweep/") + FolderLock::kFileName}));
}

TEST_F(SweepTest, UsageErrors) {
  EXPECT_EQ(Cli({"sweep", DataFile("lag_sweep.xml"), "--shard", "3/3"}).code, kExitUsage);
  EXPECT_EQ(Cli({"sweep", DataFile("lag_sweep.xml"), "--shard", "1"}).code, kExitUsage);
  EXPECT_EQ(Cli({"sweep", DataFile("lag_sweep.xml"), "-j", "0"}).code, kExitUsage);
  EXPECT_EQ(Cli({"run"}).code, kExitUsage);
  EXPECT_EQ(Cli({"run", "--study", DataFile("lag_sweep.xml")}).code, kExitUsage);  // no --index
  EXPECT_EQ(Cli({"run", "--index", "1", DataFile("noisy_lag.xml")}).code, kExitUsage);
  EXPECT_EQ(
      Cli({"run", DataFile("noisy_lag.xml"), "--study", DataFile("lag_sweep.xml"), "--index", "1"})
          .code,
      kExitUsage);
}

TEST_F(SweepTest, StudyErrorsNameTheirPlace) {
  const CliResult missing = Cli({"sweep", Out("none.xml")});
  EXPECT_EQ(missing.code, kExitFailure);
  EXPECT_NE(missing.err.find(Out("none.xml")), std::string::npos) << missing.err;
  const CliResult beyond =
      Cli({"run", "--study", DataFile("lag_sweep.xml"), "--index", "7", "-o", Out("o")});
  EXPECT_EQ(beyond.code, kExitFailure);
  EXPECT_NE(beyond.err.find("7"), std::string::npos) << beyond.err;
  dir_.Write("noisy_lag.xml", test_support::ReadFile(DataFile("noisy_lag.xml")));
  const std::string study = dir_.Write("unlogged.xml", R"(<study diagram="noisy_lag.xml">
  <seeds count="2"/>
  <keep signals="x y"/>
</study>)");
  const CliResult unlogged = Cli({"sweep", study, "-o", Out("o")});
  EXPECT_EQ(unlogged.code, kExitFailure);
  EXPECT_EQ(unlogged.err, study +
                              ":3:3: error: <keep> signal 'y' is not logged by the diagram "
                              "(it logs: x, n)\n");
  EXPECT_FALSE(std::filesystem::exists(Out("o")));

  // A varied name the diagram lacks is one error at its <parameter>, before any run.
  const std::string misnamed = dir_.Write("misnamed.xml", R"(<study diagram="noisy_lag.xml">
  <grid>
    <parameter name="variance" values="0.01 0.02"/>
    <parameter name="plant.tau" values="1 2"/>
  </grid>
</study>)");
  const CliResult unknown = Cli({"sweep", misnamed, "-o", Out("o")});
  EXPECT_EQ(unknown.code, kExitFailure);
  EXPECT_EQ(
      unknown.err.rfind(misnamed + ":4:5: error: parameter 'plant.tau' (1 in the first run): ", 0),
      0u)
      << unknown.err;
  EXPECT_NE(unknown.err.find("has no block 'plant'"), std::string::npos) << unknown.err;
  EXPECT_FALSE(std::filesystem::exists(Out("o")));
}

// The one run of the paper's diagrams in these tests: two bandwidths of Figure 4.
TEST_F(SweepTest, SmokeTestOnFigureFour) {
  const std::string study =
      dir_.Write("fig4.xml", "<study name=\"fig4\" diagram=\"" + test_support::SourceDir() +
                                 "/diagrams/paper/fig4_disturbance.xml\">"
                                 "<grid><parameter name=\"omega0\" "
                                 "values=\"20 50\"/></grid>"
                                 "<keep signals=\"y_nleso\" "
                                 "decimate=\"1000\"/></study>");
  const CliResult result = Cli({"sweep", study, "-o", Out("o"), "-q"});
  ASSERT_EQ(result.code, kExitOk) << result.err;
  const auto rows = Rows(Out("o/fig4/runs.csv"));
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0][2], "omega0");
  EXPECT_EQ(rows[0][3], "itae_nleso");
  EXPECT_NE(rows[1][3], rows[2][3]);
  EXPECT_EQ(FilesUnder(Out("o/fig4/signals")),
            (std::vector<std::string>{"run-0.csv", "run-1.csv"}));
  EXPECT_EQ(ReadJson(Out("o/fig4/summary.json"))["diagram"], "fig4_disturbance");
}

}  // namespace
}  // namespace blocksim
