#pragma once
// summary.json of a sweep. Keys, in order:
//   study, diagram (its name), seed (the study's), runs (the study's count), completed (those
//   in runs.csv), failures, interrupted,
//   quantiles  how they are computed (sweep_statistics.h),
//   indices    {name: {count, mean, std, min, max, q05, q25, q50, q75, q95,
//                      best: {index, value, values {name: value}, [seeds {name: seed}],
//                             [run_seed]}}}
//   blocksim_version
// Each index is summarised over the runs that finished (count); best is the run of the smallest
// value, the first of equals. Nulls stand for what does not exist: every statistic of an index
// no run finished, the std of one run. Nothing here depends on the machine, the time or the
// number of threads, so that a merge of shards writes the same bytes as one sweep.

#include <nlohmann/json.hpp>

#include "apps/sweep_results.h"

namespace blocksim {

nlohmann::ordered_json SweepSummary(const SweepResults& results);

}  // namespace blocksim
