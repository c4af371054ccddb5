#pragma once
// A study's runs on a pool of threads that share one StudyRunner (one compiled model), each
// thread taking the next run index from one counter. Runs are independent of each other
// (study_runs.h), so the records do not depend on the number of threads or on which thread ran
// which run.

#include <functional>
#include <string>
#include <vector>

#include "apps/study_runner.h"
#include "apps/sweep_record.h"
#include "core/study/shard.h"
#include "core/study/study_definition.h"

namespace blocksim {

// The names of the diagram's performance indices, in order.
std::vector<std::string> IndexNames(const StudyRunner& runner);

// Run k of `study`: a finished run keeps its indices and kept signals; a failed one its error,
// nan indices and no signal rows.
RunRecord RecordRun(const StudyRunner& runner, const StudyDefinition& study, int k);

struct SweepControl {
  int threads = 1;
  // Asked before each run is taken; once it says true, no thread takes another run.
  std::function<bool()> stop = [] { return false; };
  // Called after each run, on the thread that ran it, never on two threads at once.
  std::function<void(const RunRecord&)> finished = [](const RunRecord&) {};
};

// The runs of `range` that finished, by index: all of them unless `stop` stopped the sweep. An
// exception a run throws (rather than reports) ends the sweep and is rethrown here.
std::vector<RunRecord> RunSweep(const StudyRunner& runner, const StudyDefinition& study,
                                RunRange range, const SweepControl& control);

}  // namespace blocksim
