#pragma once
// The results of a sweep, or of one shard of it, as they are written (runs.csv, summary.json,
// signals/, figures) and read back by a merge: the finished runs of a range of the study's runs,
// in index order.

#include <algorithm>
#include <string>
#include <vector>

#include "apps/sweep_record.h"
#include "core/study/shard.h"
#include "core/study/study_definition.h"

namespace blocksim {

struct SweepResults {
  StudyDefinition study;
  std::string diagram;                   // the diagram's name
  RunRange range;                        // the runs asked for: all, or one shard's
  std::vector<std::string> index_names;  // the diagram's performance indices, in order
  std::vector<RunRecord> records;        // the runs of `range` that finished, by index
  bool interrupted = false;              // stopped by a signal before the whole range ran

  int failures() const {
    return static_cast<int>(std::count_if(records.begin(), records.end(),
                                          [](const RunRecord& record) { return !record.ok(); }));
  }
};

}  // namespace blocksim
