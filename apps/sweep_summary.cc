#include "apps/sweep_summary.h"

#include <iterator>

#include "apps/sweep_statistics.h"
#include "apps/version.h"
#include "core/study/study_runs.h"

namespace blocksim {
namespace {

using Json = nlohmann::ordered_json;

constexpr const char* kQuantileKeys[] = {"q05", "q25", "q50", "q75", "q95"};
static_assert(std::size(kQuantileKeys) == kSummaryQuantiles.size());

Json PointJson(const RunPoint& point) {
  Json values = Json::object();
  for (const auto& [name, value] : point.values) values[name] = value;
  Json json;
  json["values"] = std::move(values);
  if (!point.seeds.empty()) {
    Json seeds = Json::object();
    for (const auto& [name, seed] : point.seeds) seeds[name] = seed;
    json["seeds"] = std::move(seeds);
  }
  if (point.run_seed) json["run_seed"] = *point.run_seed;
  return json;
}

// The summary of index `i` over the finished runs.
Json IndexJson(const std::vector<RunRecord>& records, size_t i) {
  std::vector<double> values;
  const RunRecord* best = nullptr;
  for (const RunRecord& record : records) {
    if (!record.ok()) continue;
    const double value = record.indices[i].second;
    values.push_back(value);
    if (!best || value < best->indices[i].second) best = &record;
  }
  Json json;
  json["count"] = values.size();
  if (!best) {
    for (const char* key : {"mean", "std", "min", "max"}) json[key] = nullptr;
    for (const char* key : kQuantileKeys) json[key] = nullptr;
    json["best"] = nullptr;
    return json;
  }
  const Statistics s = Describe(values);
  json["mean"] = s.mean;
  json["std"] = s.std;  // NaN, for one run, is written as null
  json["min"] = s.min;
  json["max"] = s.max;
  for (size_t q = 0; q < kSummaryQuantiles.size(); ++q) json[kQuantileKeys[q]] = s.quantiles[q];
  Json best_json;
  best_json["index"] = best->point.index;
  best_json["value"] = best->indices[i].second;
  best_json.update(PointJson(best->point));
  json["best"] = std::move(best_json);
  return json;
}

}  // namespace

Json SweepSummary(const SweepResults& results) {
  Json summary;
  summary["study"] = results.study.name;
  summary["diagram"] = results.diagram;
  summary["seed"] = results.study.seed;
  summary["runs"] = RunCount(results.study);
  summary["completed"] = results.records.size();
  summary["failures"] = results.failures();
  summary["interrupted"] = results.interrupted;
  summary["quantiles"] =
      "linear between order statistics: Hyndman and Fan type 7, numpy.quantile's default";
  Json indices = Json::object();
  for (size_t i = 0; i < results.index_names.size(); ++i) {
    indices[results.index_names[i]] = IndexJson(results.records, i);
  }
  summary["indices"] = std::move(indices);
  summary["blocksim_version"] = kBlocksimVersion;
  return summary;
}

}  // namespace blocksim
