#pragma once
// runs.csv, the table of a study's runs: one row per finished run, in index order,
//
//   index,status,<varied parameters>,<seed parameters>[,run_seed],<performance indices>,error
//
// the varied parameters in the study's order (its grids', then its samples'), run_seed when the
// study's <seeds> names no parameter (each replicate then draws a new run seed), status "ok" or
// "failed". Numbers are in their shortest round-trip text (FormatNumber), so the file reads back
// to the very doubles and a merge of shards writes the same bytes as one sweep; a failed run's
// indices are nan; the error is RFC 4180 quoted, and empty for a run that finished.

#include <string>
#include <vector>

#include "apps/sweep_record.h"
#include "apps/sweep_results.h"
#include "core/study/study_definition.h"

namespace blocksim {

std::vector<std::string> RunsCsvHeader(const StudyDefinition& study,
                                       const std::vector<std::string>& index_names);

// Writes results.records, atomically.
void WriteRunsCsv(const std::string& path, const SweepResults& results);

struct RunsCsv {
  std::vector<std::string> index_names;
  std::vector<RunRecord> records;  // without signals (kept_signals.h reads them)
};

// Reads a runs.csv of `study`. Each row's point is StudyRun(study, index), and the row's values
// and seeds must be its values and seeds; rows must go up by index. Anything else is an Error at
// path:line:column.
RunsCsv ReadRunsCsv(const std::string& path, const StudyDefinition& study);

}  // namespace blocksim
