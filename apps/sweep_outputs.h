#pragma once
// Where a sweep's files go, and the writing and reading back of its run table:
//   DIR/<study name>/                   runs.csv, summary.json, signals/run-<k>.csv, figures/
//   DIR/<study name>/shard-<k>-of-<N>/  runs.csv, signals/run-<k>.csv, shard.json
// Every file is written atomically.

#include <filesystem>
#include <string>

#include "apps/runs_csv.h"
#include "apps/sweep_results.h"

namespace blocksim {

std::filesystem::path StudyOutputDir(const std::string& output_dir, const StudyDefinition& study);
std::filesystem::path ShardOutputDir(const std::string& output_dir, const StudyDefinition& study,
                                     int shard, int shards);

// runs.csv and the kept signals of the finished runs into `dir` (created if needed). The signal
// files of the other runs of results.range (failed, or not run) are removed, so that none left by
// an earlier sweep is taken for this one's.
void WriteRunTable(const SweepResults& results, const std::filesystem::path& dir);

// What WriteRunTable wrote, signals included.
RunsCsv ReadRunTable(const std::filesystem::path& dir, const StudyDefinition& study);

// The run table, summary.json and the figures (sweep_figures.h): what a whole sweep, or a merge
// of its shards, writes.
void WriteStudyOutputs(const SweepResults& results, const std::filesystem::path& dir);

}  // namespace blocksim
