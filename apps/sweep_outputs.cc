#include "apps/sweep_outputs.h"

#include "apps/kept_signals.h"
#include "apps/metrics.h"
#include "apps/output_directory.h"
#include "apps/sweep_figures.h"
#include "apps/sweep_summary.h"

namespace blocksim {

namespace fs = std::filesystem;

fs::path StudyOutputDir(const std::string& output_dir, const StudyDefinition& study) {
  return fs::path(output_dir) / study.name;
}

fs::path ShardOutputDir(const std::string& output_dir, const StudyDefinition& study, int shard,
                        int shards) {
  return StudyOutputDir(output_dir, study) /
         ("shard-" + std::to_string(shard) + "-of-" + std::to_string(shards));
}

void WriteRunTable(const SweepResults& results, const fs::path& dir) {
  CreateOutputDirectory(dir);
  WriteRunsCsv((dir / "runs.csv").string(), results);
  if (results.study.keep.signals.empty()) return;
  CreateOutputDirectory(dir / "signals");
  auto record = results.records.begin();
  for (int k = results.range.begin; k < results.range.end; ++k) {
    const fs::path path = KeptSignalsPath(dir, k);
    const bool finished = record != results.records.end() && record->point.index == k;
    if (finished && record->ok()) {
      record->signals.WriteCsv(path.string());
    } else {
      std::error_code ignored;
      fs::remove(path, ignored);
    }
    if (finished) ++record;
  }
}

RunsCsv ReadRunTable(const fs::path& dir, const StudyDefinition& study) {
  RunsCsv table = ReadRunsCsv((dir / "runs.csv").string(), study);
  if (study.keep.signals.empty()) return table;
  for (RunRecord& record : table.records) {
    record.signals =
        record.ok() ? ReadKeptSignals(KeptSignalsPath(dir, record.point.index).string(), study.keep)
                    : SignalLog(study.keep.signals);
  }
  return table;
}

void WriteStudyOutputs(const SweepResults& results, const fs::path& dir) {
  WriteRunTable(results, dir);
  WriteMetrics(SweepSummary(results), (dir / "summary.json").string());
  WriteSweepFigures(results.study, results.records, dir.string());
}

}  // namespace blocksim
