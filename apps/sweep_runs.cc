#include "apps/sweep_runs.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <limits>
#include <mutex>
#include <optional>
#include <thread>

#include "apps/study_run_overrides.h"
#include "core/study/study_runs.h"

namespace blocksim {

std::vector<std::string> IndexNames(const StudyRunner& runner) {
  std::vector<std::string> names;
  for (const CompiledModel::NamedIndex& index : runner.model().PerformanceIndices()) {
    names.push_back(index.name);
  }
  return names;
}

RunRecord RecordRun(const StudyRunner& runner, const StudyDefinition& study, int k) {
  RunRecord record;
  record.point = StudyRun(study, k);
  StudyRunResult result =
      runner.Run(StudyRunOverrides(record.point), record.point.run_seed, &study.keep);
  record.error = std::move(result.error);
  if (!record.ok()) {
    // A run that failed part-way has indices, but of a run cut short: not comparable.
    for (const std::string& name : IndexNames(runner)) {
      record.indices.emplace_back(name, std::numeric_limits<double>::quiet_NaN());
    }
    record.signals = SignalLog(study.keep.signals);
    return record;
  }
  record.indices = std::move(result.indices);
  record.signals = std::move(result.log);
  return record;
}

std::vector<RunRecord> RunSweep(const StudyRunner& runner, const StudyDefinition& study,
                                RunRange range, const SweepControl& control) {
  std::vector<std::optional<RunRecord>> slots(range.size());
  std::atomic<int> next = range.begin;
  std::atomic<bool> failed = false;
  std::exception_ptr failure;
  std::mutex mutex;  // for `finished` and `failure`
  auto work = [&] {
    while (!failed && !control.stop()) {
      const int k = next++;
      if (k >= range.end) return;
      try {
        RunRecord record = RecordRun(runner, study, k);
        const std::lock_guard lock(mutex);
        control.finished(record);
        slots[k - range.begin] = std::move(record);
      } catch (...) {
        const std::lock_guard lock(mutex);
        if (!failure) failure = std::current_exception();
        failed = true;
      }
    }
  };
  std::vector<std::thread> threads;
  for (int t = 1; t < std::min(control.threads, range.size()); ++t) threads.emplace_back(work);
  work();  // this thread is one of the pool
  for (std::thread& thread : threads) thread.join();
  if (failure) std::rethrow_exception(failure);
  std::vector<RunRecord> records;
  for (std::optional<RunRecord>& slot : slots) {
    if (slot) records.push_back(std::move(*slot));
  }
  return records;
}

}  // namespace blocksim
