// `blocksim merge`: shards of a study merged give the bytes of the unsharded sweep, and shards
// that are not one whole study are refused with a message that says what is wrong.

#include <gtest/gtest.h>

#include <filesystem>

#include "tests/cli/cli_fixture.h"

namespace blocksim {
namespace {

namespace fs = std::filesystem;

class MergeTest : public ::testing::Test {
 protected:
  std::string Out(const std::string& name) const { return dir_.path() + "/" + name; }

  // Runs shards `shards` of N of `study` into Out("shards"); returns their folders. Each exits
  // with `code`.
  std::vector<std::string> Shards(const std::string& study, const std::string& name,
                                  const std::vector<int>& shards, int n, int code = kExitOk) {
    std::vector<std::string> dirs;
    for (const int k : shards) {
      const std::string shard = std::to_string(k) + "/" + std::to_string(n);
      EXPECT_EQ(Cli({"sweep", study, "--shard", shard, "-o", Out("shards"), "-q"}).code, code)
          << shard;
      dirs.push_back(
          Out("shards/" + name + "/shard-" + std::to_string(k) + "-of-" + std::to_string(n)));
    }
    return dirs;
  }

  CliResult Merge(std::vector<std::string> dirs) {
    dirs.insert(dirs.begin(), "merge");
    dirs.insert(dirs.end(), {"-o", Out("merged")});
    return Cli(dirs);
  }

  test_support::ScratchDir dir_;
};

TEST_F(MergeTest, ShardsMergeIntoTheBytesOfOneSweep) {
  // 7 runs in 3 shards of 2, 2 and 3 runs; given out of order.
  const std::vector<std::string> shards =
      Shards(DataFile("lag_sweep.xml"), "lag_sweep", {2, 0, 1}, 3);
  EXPECT_EQ(FilesUnder(shards[0]),
            (std::vector<std::string>{"runs.csv", "shard.json", "signals/run-4.csv",
                                      "signals/run-5.csv", "signals/run-6.csv"}));
  const CliResult merged = Merge(shards);
  ASSERT_EQ(merged.code, kExitOk) << merged.err;
  EXPECT_EQ(merged.out.rfind("lag_sweep: 7 runs, 0 failed -> " + Out("merged") +
                                 "/lag_sweep/\n"
                                 "wall time ",
                             0),
            0u)
      << merged.out;
  ASSERT_EQ(Cli({"sweep", DataFile("lag_sweep.xml"), "-o", Out("whole"), "-q"}).code, kExitOk);
  const std::vector<std::string> files = FilesUnder(Out("whole/lag_sweep"));
  ASSERT_EQ(files.size(), 11u);  // with the figures
  EXPECT_EQ(FilesUnder(Out("merged/lag_sweep")), files);
  for (const std::string& file : files) {
    EXPECT_TRUE(test_support::ReadFile(Out("whole/lag_sweep/" + file)) ==
                test_support::ReadFile(Out("merged/lag_sweep/" + file)))
        << file;
  }
}

TEST_F(MergeTest, AFailedRunMergesLikeTheOthers) {
  // Run 1 of 0..2 fails: shard 0 of 2 (run 0) finishes, shard 1 (runs 1 and 2) has a failure.
  std::vector<std::string> shards = Shards(DataFile("lag_failing.xml"), "lag_failing", {0}, 2);
  shards.push_back(Shards(DataFile("lag_failing.xml"), "lag_failing", {1}, 2, kExitFailure)[0]);
  EXPECT_EQ(Merge(shards).code, kExitFailure);  // as the whole sweep: a run failed
  EXPECT_EQ(Cli({"sweep", DataFile("lag_failing.xml"), "-o", Out("whole"), "-q"}).code,
            kExitFailure);
  ASSERT_EQ(FilesUnder(Out("merged/lag_failing")), FilesUnder(Out("whole/lag_failing")));
  for (const std::string& file : FilesUnder(Out("whole/lag_failing"))) {
    EXPECT_TRUE(test_support::ReadFile(Out("whole/lag_failing/" + file)) ==
                test_support::ReadFile(Out("merged/lag_failing/" + file)))
        << file;
  }
}

TEST_F(MergeTest, AMissingShardIsNamed) {
  const CliResult result = Merge(Shards(DataFile("lag_sweep.xml"), "lag_sweep", {0, 2}, 3));
  EXPECT_EQ(result.code, kExitFailure);
  EXPECT_EQ(result.err,
            "blocksim merge: error: shard 1 of 3 of study 'lag_sweep' is missing (a folder "
            "shard-1-of-3): a merge needs every shard once\n");
  EXPECT_FALSE(fs::exists(Out("merged")));
}

TEST_F(MergeTest, AShardGivenTwiceIsNamed) {
  std::vector<std::string> shards = Shards(DataFile("lag_sweep.xml"), "lag_sweep", {0, 1}, 2);
  shards.push_back(shards[0]);
  const CliResult result = Merge(shards);
  EXPECT_EQ(result.code, kExitFailure);
  EXPECT_NE(result.err.find("shard 0 of 2 is given twice"), std::string::npos) << result.err;
}

TEST_F(MergeTest, ShardsOfDifferentStudiesAreRefused) {
  const std::vector<std::string> a = Shards(DataFile("lag_sweep.xml"), "lag_sweep", {0}, 2);
  const std::vector<std::string> b =
      Shards(DataFile("lag_failing.xml"), "lag_failing", {1}, 2, kExitFailure);
  const CliResult result = Merge({a[0], b[0]});
  EXPECT_EQ(result.code, kExitFailure);
  EXPECT_NE(result.err.find(b[0] + ": error: a shard of study 'lag_failing'"), std::string::npos)
      << result.err;
  EXPECT_NE(result.err.find("shards of different studies"), std::string::npos) << result.err;
}

TEST_F(MergeTest, ShardsSplitDifferentlyAreRefused) {
  const std::vector<std::string> a = Shards(DataFile("lag_sweep.xml"), "lag_sweep", {0}, 2);
  const std::vector<std::string> b = Shards(DataFile("lag_sweep.xml"), "lag_sweep", {1}, 3);
  const CliResult result = Merge({a[0], b[0]});
  EXPECT_EQ(result.code, kExitFailure);
  EXPECT_NE(result.err.find("shard 1 of 3, but"), std::string::npos) << result.err;
}

TEST_F(MergeTest, AStudyEditedSinceTheShardsIsRefused) {
  dir_.Write("noisy_lag.xml", test_support::ReadFile(DataFile("noisy_lag.xml")));
  const std::string study =
      dir_.Write("study.xml", test_support::ReadFile(DataFile("lag_sweep.xml")));
  const std::vector<std::string> shards = Shards(study, "lag_sweep", {0, 1}, 2);
  dir_.Write("study.xml", test_support::ReadFile(DataFile("lag_sweep.xml")) + "<!-- edited -->\n");
  const CliResult result = Merge(shards);
  EXPECT_EQ(result.code, kExitFailure);
  EXPECT_NE(result.err.find(study + ": error: the study file has changed since the shards ran"),
            std::string::npos)
      << result.err;
}

TEST_F(MergeTest, AFolderThatIsNoShardIsNamed) {
  const CliResult result = Merge({dir_.path()});
  EXPECT_EQ(result.code, kExitFailure);
  EXPECT_NE(result.err.find(dir_.path() + "/shard.json: error: cannot open file"),
            std::string::npos)
      << result.err;
}

}  // namespace
}  // namespace blocksim
