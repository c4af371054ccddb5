#include "core/study/study_runs.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <thread>
#include <utility>
#include <vector>

#include "core/base/errors.h"
#include "core/study/shard.h"

namespace blocksim {
namespace {

using Values = std::vector<std::pair<std::string, double>>;

std::vector<RunPoint> AllRuns(const StudyDefinition& study) {
  std::vector<RunPoint> runs;
  for (int k = 0; k < RunCount(study); ++k) runs.push_back(StudyRun(study, k));
  return runs;
}

TEST(StudyRunsTest, CrossedGridVariesTheLastParameterFastest) {
  StudyDefinition study;
  study.grids.push_back({GridCombine::kCross, {{"a", {1, 2}}, {"b", {10, 20, 30}}}});
  const std::vector<RunPoint> runs = AllRuns(study);
  ASSERT_EQ(runs.size(), 6u);
  const double expected[6][2] = {{1, 10}, {1, 20}, {1, 30}, {2, 10}, {2, 20}, {2, 30}};
  for (int k = 0; k < 6; ++k) {
    EXPECT_EQ(runs[k].index, k);
    EXPECT_EQ(runs[k].grid_point, k);
    EXPECT_EQ(runs[k].values, (Values{{"a", expected[k][0]}, {"b", expected[k][1]}}));
    EXPECT_TRUE(runs[k].seeds.empty());
    EXPECT_EQ(runs[k].run_seed, std::nullopt);
  }
}

TEST(StudyRunsTest, ZippedGridTakesValuesTogether) {
  StudyDefinition study;
  study.grids.push_back({GridCombine::kZip, {{"a", {1, 2, 3}}, {"b", {4, 5, 6}}}});
  const std::vector<RunPoint> runs = AllRuns(study);
  ASSERT_EQ(runs.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(runs[k].values, (Values{{"a", 1.0 + k}, {"b", 4.0 + k}}));
  }
}

TEST(StudyRunsTest, GridsAreCrossedTheFirstOutermost) {
  StudyDefinition study;
  study.grids.push_back({GridCombine::kZip, {{"a", {1, 2}}, {"b", {3, 4}}}});
  study.grids.push_back({GridCombine::kCross, {{"c", {5, 6, 7}}}});
  const std::vector<RunPoint> runs = AllRuns(study);
  ASSERT_EQ(runs.size(), 6u);
  EXPECT_EQ(runs[0].values, (Values{{"a", 1}, {"b", 3}, {"c", 5}}));
  EXPECT_EQ(runs[2].values, (Values{{"a", 1}, {"b", 3}, {"c", 7}}));
  EXPECT_EQ(runs[3].values, (Values{{"a", 2}, {"b", 4}, {"c", 5}}));
  EXPECT_EQ(runs[5].values, (Values{{"a", 2}, {"b", 4}, {"c", 7}}));
}

// 3 grid points x 4 samples x 5 replicates = 60 runs, with two seed parameters.
StudyDefinition Everything() {
  StudyDefinition study;
  study.name = "everything";
  study.seed = 11;
  study.grids.push_back({GridCombine::kCross, {{"omega0", {10, 20, 35}}}});
  study.samples = Samples{4,
                          SampleMethod::kRandom,
                          {{"R", UniformDistribution{0.12, 0.19}},
                           {"J", NormalDistribution{0.2752, 0.02, Interval{0.2, 0.35}}}}};
  study.seeds = Seeds{5, {"noise_seed", "drive/noise.seed"}};
  return study;
}

TEST(StudyRunsTest, GridCrossesSamplesCrossesReplicates) {
  const StudyDefinition study = Everything();
  const StudyShape shape = Shape(study);
  EXPECT_EQ(shape.grid_points, 3);
  EXPECT_EQ(shape.samples, 4);
  EXPECT_EQ(shape.replicates, 5);
  ASSERT_EQ(RunCount(study), 60);
  const double omega0[] = {10, 20, 35};
  for (int k = 0; k < 60; ++k) {
    const RunPoint run = StudyRun(study, k);
    EXPECT_EQ(run.index, k);
    EXPECT_EQ((run.grid_point * 4 + run.sample) * 5 + run.replicate, k);
    ASSERT_EQ(run.values.size(), 3u);  // grid values, then sampled ones
    EXPECT_EQ(run.values[0], (std::pair<std::string, double>{"omega0", omega0[run.grid_point]}));
    EXPECT_EQ(run.values[1].first, "R");
    EXPECT_EQ(run.values[2].first, "J");
    ASSERT_EQ(run.seeds.size(), 2u);
    EXPECT_EQ(run.seeds[0].first, "noise_seed");
    EXPECT_EQ(run.seeds[1].first, "drive/noise.seed");
  }
}

TEST(StudyRunsTest, EveryGridPointSeesTheSameSamplesAndSeeds) {
  const StudyDefinition study = Everything();
  for (int s = 0; s < 4; ++s) {
    for (int r = 0; r < 5; ++r) {
      const RunPoint first = StudyRun(study, (0 * 4 + s) * 5 + r);
      for (int g = 1; g < 3; ++g) {
        const RunPoint other = StudyRun(study, (g * 4 + s) * 5 + r);
        EXPECT_EQ(Values(other.values.begin() + 1, other.values.end()),
                  Values(first.values.begin() + 1, first.values.end()));
        EXPECT_EQ(other.seeds, first.seeds);
      }
      // Replicates of one sample share its values, not its seeds.
      EXPECT_EQ(StudyRun(study, s * 5).values, StudyRun(study, s * 5 + r).values);
    }
  }
}

TEST(StudyRunsTest, SeedsAreDistinctAcrossTheRunsOfAGridPointAndBelow2To53) {
  StudyDefinition study = Everything();
  study.samples->count = 50;
  study.seeds->count = 40;  // 2000 (sample, replicate) pairs
  std::set<std::uint64_t> seeds[2];
  for (int k = 0; k < 2000; ++k) {  // the first grid point
    const RunPoint run = StudyRun(study, k);
    for (int i = 0; i < 2; ++i) {
      EXPECT_LT(run.seeds[i].second, std::uint64_t{1} << 53);
      seeds[i].insert(run.seeds[i].second);
    }
    EXPECT_NE(run.seeds[0].second, run.seeds[1].second);  // each parameter its own stream
  }
  EXPECT_EQ(seeds[0].size(), 2000u);
  EXPECT_EQ(seeds[1].size(), 2000u);
}

TEST(StudyRunsTest, SeedsDependOnTheStudySeedAndIndexAlone) {
  const StudyDefinition study = Everything();
  StudyDefinition copy = Everything();
  copy.name = "renamed";  // the name is no part of the random numbers
  StudyDefinition reseeded = Everything();
  reseeded.seed = 12;
  for (int k = 0; k < 60; ++k) {
    EXPECT_EQ(StudyRun(copy, k).seeds, StudyRun(study, k).seeds);
    EXPECT_EQ(StudyRun(copy, k).values, StudyRun(study, k).values);
    EXPECT_NE(StudyRun(reseeded, k).seeds[0], StudyRun(study, k).seeds[0]);
    EXPECT_NE(StudyRun(reseeded, k).values[1], StudyRun(study, k).values[1]);
  }
}

TEST(StudyRunsTest, SeedsWithoutParametersVaryTheRunSeed) {
  StudyDefinition study;
  study.seeds = Seeds{100, {}};
  std::set<std::uint64_t> seeds;
  for (int k = 0; k < 100; ++k) {
    const RunPoint run = StudyRun(study, k);
    EXPECT_TRUE(run.seeds.empty());
    ASSERT_TRUE(run.run_seed);
    EXPECT_EQ(run.replicate, k);
    seeds.insert(*run.run_seed);
  }
  EXPECT_EQ(seeds.size(), 100u);
  EXPECT_EQ(StudyRun(Everything(), 0).run_seed, std::nullopt);
}

TEST(StudyRunsTest, RunKAloneEqualsRunKOfTheWholeListHoweverSplit) {
  StudyDefinition study = Everything();
  study.samples->method = SampleMethod::kLatinHypercube;
  const std::vector<RunPoint> forward = AllRuns(study);
  const int n = static_cast<int>(forward.size());
  for (int k = n - 1; k >= 0; --k) EXPECT_EQ(StudyRun(study, k), forward[k]) << k;
  // Four threads, a shard each, run by run into their own slots.
  std::vector<RunPoint> threaded(n);
  std::vector<std::thread> threads;
  for (int shard = 0; shard < 4; ++shard) {
    threads.emplace_back([&, shard] {
      const RunRange range = Shard(n, shard, 4);
      for (int k = range.begin; k < range.end; ++k) threaded[k] = StudyRun(study, k);
    });
  }
  for (std::thread& thread : threads) thread.join();
  EXPECT_EQ(threaded, forward);
}

TEST(StudyRunsTest, RunsOutsideTheStudyThrow) {
  const StudyDefinition study = Everything();
  EXPECT_THROW(StudyRun(study, -1), Error);
  EXPECT_THROW(StudyRun(study, 60), Error);
  StudyDefinition invalid = study;
  invalid.samples->count = 0;
  EXPECT_THROW(RunCount(invalid), Error);
  EXPECT_THROW(StudyRun(invalid, 0), Error);
}

TEST(StudyRunsTest, ValuesFollowTheDocumentedFormulasToTheBit) {
  // Run 37 = (1 * 4 + 3) * 5 + 2. The uniform value and the seeds were computed by a separate
  // Python transcription of the formulas in counter_random.h and study_runs.h; they involve
  // integer arithmetic and exact scalings only, so they are these bits on every platform. The
  // truncated normal goes through erfc and log, whose last bits may differ between C
  // libraries, so it is pinned to this implementation within rounding.
  const RunPoint run = StudyRun(Everything(), 37);
  EXPECT_EQ(run.grid_point, 1);
  EXPECT_EQ(run.sample, 3);
  EXPECT_EQ(run.replicate, 2);
  EXPECT_EQ(run.values[1].second, 0x1.7f40b630dec83p-3);  // 0.18713514649047988
  EXPECT_NEAR(run.values[2].second, 0.28656576524304606, 1e-15);
  EXPECT_EQ(run.seeds[0].second, 5483083274699696u);
  EXPECT_EQ(run.seeds[1].second, 5457561675122371u);
}

}  // namespace
}  // namespace blocksim
