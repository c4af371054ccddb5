#include "apps/sweep_report.h"

#include <cstdio>

#include "core/study/study_runs.h"

namespace blocksim {
namespace {

std::string RunsText(const SweepResults& results) {
  const int run_count = RunCount(results.study);
  const std::string completed = std::to_string(results.records.size());
  if (results.interrupted) {
    return completed + " of " + std::to_string(results.range.size()) +
           " runs finished (interrupted)";
  }
  if (results.range.size() == run_count) return completed + " runs";
  if (results.range.size() == 0) return "no runs of " + std::to_string(run_count);
  return "runs " + std::to_string(results.range.begin) + " to " +
         std::to_string(results.range.end - 1) + " of " + std::to_string(run_count);
}

}  // namespace

void ReportSweep(const SweepResults& results, const std::filesystem::path& dir, bool quiet,
                 std::ostream& out, std::ostream& err) {
  if (!quiet) {
    out << results.study.name << ": " << RunsText(results) << ", " << results.failures()
        << " failed -> " << (dir / "").string() << '\n';
  }
  for (const RunRecord& record : results.records) {
    if (record.ok()) continue;
    err << "blocksim: " << results.failures() << " of " << results.records.size()
        << " runs failed; the first, run " << record.point.index << ": " << record.error << '\n';
    return;
  }
}

std::string WallTimeLine(double seconds, int threads) {
  char text[64];
  std::snprintf(text, sizeof text, "wall time %.3g s", seconds);
  if (threads == 0) return text;
  return text + (", " + std::to_string(threads) + (threads == 1 ? " thread" : " threads"));
}

}  // namespace blocksim
