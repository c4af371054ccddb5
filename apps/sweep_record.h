#pragma once
// What a study keeps of one run: its point (index, varied values, seeds), whether it finished,
// the final value of every performance index, and the signals the study keeps. A sweep collects
// these, writes them as rows of runs.csv, summarises them and draws them; a merge reads them
// back from shards.

#include <string>
#include <utility>
#include <vector>

#include "core/signal_log.h"
#include "core/study/study_runs.h"

namespace blocksim {

struct RunRecord {
  RunPoint point;
  std::string error;                                    // empty: the run finished
  std::vector<std::pair<std::string, double>> indices;  // as CompiledModel::PerformanceIndices
  SignalLog signals{{}};  // the kept signals, decimated; empty columns when none are kept

  bool ok() const { return error.empty(); }
};

}  // namespace blocksim
