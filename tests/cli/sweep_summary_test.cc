// summary.json against numbers computed by hand: the mean, the sample standard deviation and
// the type-7 quantiles of a small sample, with the failed runs counted but not summarised.

#include "apps/sweep_summary.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "apps/sweep_statistics.h"

namespace blocksim {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

TEST(SweepStatistics, OneTwoThreeFour) {
  const Statistics s = Describe({3, 1, 4, 2});
  EXPECT_EQ(s.count, 4);
  EXPECT_EQ(s.mean, 2.5);
  EXPECT_DOUBLE_EQ(s.std, std::sqrt(5.0 / 3.0));  // squares 2.25 + 0.25 + 0.25 + 2.25 over 3
  EXPECT_EQ(s.min, 1);
  EXPECT_EQ(s.max, 4);
  // Q(p) = x_j + (h - j)(x_(j+1) - x_j), h = 3 p: h = 0.15, 0.75, 1.5, 2.25, 2.85.
  EXPECT_DOUBLE_EQ(s.quantiles[0], 1.15);
  EXPECT_DOUBLE_EQ(s.quantiles[1], 1.75);
  EXPECT_DOUBLE_EQ(s.quantiles[2], 2.5);
  EXPECT_DOUBLE_EQ(s.quantiles[3], 3.25);
  EXPECT_DOUBLE_EQ(s.quantiles[4], 3.85);
}

TEST(SweepStatistics, OneValue) {
  const Statistics s = Describe({7});
  EXPECT_EQ(s.mean, 7);
  EXPECT_TRUE(std::isnan(s.std));
  for (const double q : s.quantiles) EXPECT_EQ(q, 7);
}

TEST(SweepStatistics, QuantileEnds) {
  EXPECT_EQ(Quantile({1, 2, 10}, 0), 1);
  EXPECT_EQ(Quantile({1, 2, 10}, 1), 10);
  EXPECT_EQ(Quantile({1, 2, 10}, 0.75), 6);
}

RunRecord Record(int index, double omega0, double j, std::string error = "") {
  RunRecord record;
  record.point.index = index;
  record.point.values = {{"omega0", omega0}};
  record.error = std::move(error);
  record.indices = {{"J", j}};
  return record;
}

TEST(SweepSummary, StatisticsOfTheFinishedRuns) {
  SweepResults results;
  results.study.name = "s";
  results.study.seed = 9;
  results.study.grids = {{GridCombine::kCross, {{"omega0", {10, 20, 30, 40, 50}}}}};
  results.diagram = "d";
  results.range = {0, 5};
  results.index_names = {"J"};
  results.records = {Record(0, 10, 3), Record(1, 20, 1), Record(2, 30, kNan, "blew up"),
                     Record(3, 40, 4), Record(4, 50, 2)};
  const nlohmann::ordered_json summary = SweepSummary(results);
  EXPECT_EQ(summary["study"], "s");
  EXPECT_EQ(summary["diagram"], "d");
  EXPECT_EQ(summary["seed"], 9);
  EXPECT_EQ(summary["runs"], 5);
  EXPECT_EQ(summary["completed"], 5);
  EXPECT_EQ(summary["failures"], 1);
  EXPECT_EQ(summary["interrupted"], false);
  const auto& j = summary["indices"]["J"];
  EXPECT_EQ(j["count"], 4);
  EXPECT_EQ(j["mean"], 2.5);
  EXPECT_DOUBLE_EQ(j["std"].get<double>(), std::sqrt(5.0 / 3.0));
  EXPECT_EQ(j["min"], 1);
  EXPECT_EQ(j["max"], 4);
  EXPECT_DOUBLE_EQ(j["q25"].get<double>(), 1.75);
  EXPECT_EQ(j["q50"], 2.5);
  EXPECT_EQ(j["best"],
            nlohmann::ordered_json::parse(R"({"index": 1, "value": 1, "values": {"omega0": 20}})"));
  EXPECT_EQ(summary.back(), summary["blocksim_version"]);
}

TEST(SweepSummary, AnIndexNoRunFinishedIsNull) {
  SweepResults results;
  results.study.grids = {{GridCombine::kCross, {{"omega0", {10}}}}};
  results.range = {0, 1};
  results.index_names = {"J"};
  results.records = {Record(0, 10, kNan, "failed")};
  const auto j = SweepSummary(results)["indices"]["J"];
  EXPECT_EQ(j["count"], 0);
  EXPECT_TRUE(j["mean"].is_null());
  EXPECT_TRUE(j["q95"].is_null());
  EXPECT_TRUE(j["best"].is_null());
}

TEST(SweepSummary, TheBestRunCarriesItsSeeds) {
  SweepResults results;
  results.study.seeds = Seeds{2, {}};
  results.range = {0, 2};
  results.index_names = {"J"};
  RunRecord a, b;
  a.point.index = 0;
  a.point.run_seed = 77;
  a.indices = {{"J", 2}};
  b.point.index = 1;
  b.point.run_seed = 88;
  b.indices = {{"J", 2}};  // a tie: the first run is the best
  results.records = {a, b};
  EXPECT_EQ(
      SweepSummary(results)["indices"]["J"]["best"],
      nlohmann::ordered_json::parse(R"({"index": 0, "value": 2, "values": {}, "run_seed": 77})"));
}

}  // namespace
}  // namespace blocksim
