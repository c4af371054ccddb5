#include "apps/sweep_command.h"

#include <algorithm>
#include <chrono>
#include <exception>
#include <filesystem>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "apps/error_report.h"
#include "apps/folder_lock.h"
#include "apps/interrupt_signals.h"
#include "apps/kept_signals.h"
#include "apps/output_directory.h"
#include "apps/shard_manifest.h"
#include "apps/study_runner.h"
#include "apps/sweep_outputs.h"
#include "apps/sweep_progress.h"
#include "apps/sweep_report.h"
#include "apps/sweep_runs.h"
#include "apps/varied_parameters.h"
#include "core/loader/diagram_source.h"
#include "core/loader/study_parser.h"
#include "core/study/study_runs.h"

namespace blocksim {
namespace {

namespace fs = std::filesystem;

int Threads(const SweepOptions& options, RunRange range) {
  const int wanted = options.threads > 0
                         ? options.threads
                         : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  return std::max(1, std::min(wanted, range.size()));
}

// The logged columns of the compiled diagram, as a run's log names them.
std::vector<std::string> LoggedColumns(const StudyRunner& runner) {
  return Simulator(runner.model(), runner.loaded().config, runner.loaded().logs).log().names();
}

// Runs results.range with a progress bar, stopping at SIGINT or SIGTERM; fills the records and
// returns the signal that stopped the sweep, or 0.
int RunWithProgress(const StudyRunner& runner, const SweepOptions& options, int threads,
                    SweepResults& results, std::ostream& err) {
  std::optional<SweepProgress> progress;
  if (options.progress && !options.quiet) {
    progress.emplace(err, results.study.name, results.range.size());
  }
  int done = 0, failed = 0;
  const InterruptSignals interrupt;
  SweepControl control;
  control.threads = threads;
  control.stop = [&] { return interrupt.signal() != 0; };
  control.finished = [&](const RunRecord& record) {
    ++done;
    failed += !record.ok();
    if (progress) progress->Update(done, failed);
  };
  results.records = RunSweep(runner, results.study, results.range, control);
  // A signal that came after the last run was taken stopped nothing.
  results.interrupted = static_cast<int>(results.records.size()) < results.range.size();
  return results.interrupted ? interrupt.signal() : 0;
}

// A shard's run table and shard.json, or the whole study's outputs.
void WriteResults(const SweepOptions& options, const SweepResults& results, const XmlSource& xml,
                  const fs::path& dir) {
  if (!options.shard) {
    WriteStudyOutputs(results, dir);
    return;
  }
  WriteRunTable(results, dir);
  WriteShardManifest({.study = results.study.name,
                      .study_file = options.study,
                      .study_hash = StudyHash(xml.text()),
                      .diagram = results.diagram,
                      .shard = options.shard->shard,
                      .shards = options.shard->shards,
                      .runs = results.range,
                      .run_count = RunCount(results.study),
                      .completed = static_cast<int>(results.records.size()),
                      .interrupted = results.interrupted},
                     (dir / "shard.json").string());
}

int Sweep(const SweepOptions& options, const BlockRegistry& registry, std::ostream& out,
          std::ostream& err) {
  const auto start = std::chrono::steady_clock::now();
  const XmlSource xml = XmlSource::Read(options.study);
  const StudySpec spec = ParseStudy(xml);
  SweepResults results;
  results.study = spec.definition;
  const int run_count = RunCount(results.study);
  results.range = options.shard ? Shard(run_count, options.shard->shard, options.shard->shards)
                                : RunRange{0, run_count};
  const DiagramSource source = DiagramSource::Read(results.study.diagram);
  LoadOptions base;
  base.limits = options.limits;
  const StudyRunner runner(source, registry, base);
  CheckVariedParameters(spec, source, registry);
  CheckKeptSignals(results.study.keep, LoggedColumns(runner), spec.keep);
  results.diagram = runner.loaded().name;
  results.index_names = IndexNames(runner);
  const fs::path dir = options.shard ? ShardOutputDir(options.output_dir, results.study,
                                                      options.shard->shard, options.shard->shards)
                                     : StudyOutputDir(options.output_dir, results.study);
  CreateOutputDirectory(dir);  // a folder that cannot be written fails before the runs
  const FolderLock lock(dir);
  const int threads = Threads(options, results.range);
  const int signal = RunWithProgress(runner, options, threads, results, err);

  WriteResults(options, results, xml, dir);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ReportSweep(results, dir, options.quiet, out, err);
  if (!options.quiet) out << WallTimeLine(seconds, threads) << '\n';
  if (signal) {
    err << "blocksim: interrupted by " << InterruptSignals::Name(signal) << ": wrote the "
        << results.records.size() << " of " << results.range.size() << " runs that finished\n";
    return InterruptSignals::ExitCode(signal);
  }
  return results.failures() ? 1 : 0;
}

}  // namespace

int SweepCommand(const SweepOptions& options, const BlockRegistry& registry, std::ostream& out,
                 std::ostream& err) {
  try {
    return Sweep(options, registry, out, err);
  } catch (const std::exception& error) {
    err << ErrorReport(error, options.study) << '\n';
    return 1;
  }
}

}  // namespace blocksim
