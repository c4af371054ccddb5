#include "apps/run_command.h"

#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <functional>
#include <optional>
#include <set>

#include "apps/error_report.h"
#include "apps/figure_builder.h"
#include "apps/folder_lock.h"
#include "apps/interrupt_signals.h"
#include "apps/metrics.h"
#include "apps/output_directory.h"
#include "apps/prepared_diagram.h"
#include "apps/progress_bar.h"
#include "apps/run_watch.h"
#include "apps/seed_warning.h"
#include "apps/stale_outputs.h"
#include "apps/step_profile_output.h"
#include "apps/study_run_overrides.h"
#include "core/base/errors.h"
#include "core/base/numbers.h"
#include "core/loader/study_parser.h"
#include "core/study/study_runs.h"
#include "renderer/gl_preload.h"
#include "renderer/render.h"

namespace blocksim {
namespace {

namespace fs = std::filesystem;

RunOutcome Simulate(Simulator& simulator, const std::string& file, const std::string& name,
                    bool progress, RunWatch& watch, std::ostream& err) {
  std::optional<ProgressBar> bar;
  if (progress) bar.emplace(err, name, simulator.config().start, simulator.config().stop);
  simulator.SetProgressCallback([&](double time) {
    watch.Check();
    if (bar) bar->Update(time);
  });
  RunOutcome outcome;
  const auto start = std::chrono::steady_clock::now();
  watch.Start();
  try {
    outcome.wall_seconds = simulator.Run().wall_seconds;
    return outcome;
  } catch (const RunStopped& stopped) {
    outcome.status = stopped.status();
    outcome.error = ErrorReport(stopped, file) + " at t = " + FormatNumber(simulator.time()) + " s";
  } catch (const SimulationError& error) {
    outcome.status = RunStatus::kError;
    outcome.error = ErrorReport(error, file);
    outcome.error_time = error.time();
  } catch (const std::exception& error) {
    outcome.status = RunStatus::kError;
    outcome.error = ErrorReport(error, file);
  }
  outcome.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return outcome;
}

// signals.csv, then the figures (only of a run that finished, and not with --no-figures: a figure
// drawn from part of a run would look like the whole), then metrics.json, which says how far all of
// that got. A file that cannot be written makes the run an error; the files this run did not write
// are then stale. The figures wait for `graphics`, if any, to have made the graphics ready.
RunOutcome WriteOutputs(const PreparedDiagram& prepared, RunOutcome outcome,
                        const RunOptions& options, const fs::path& dir,
                        renderer::GlPreload* graphics) {
  const Simulator& simulator = prepared.simulator();
  const auto write = [&](const std::string& file, const std::function<void(const fs::path&)>& how) {
    try {
      how(dir / file);
      outcome.kept.push_back(file);
    } catch (const std::exception& error) {
      outcome.status = RunStatus::kError;
      outcome.error = ErrorReport(error, prepared.loaded().path);
    }
  };
  write("signals.csv", [&](const fs::path& path) {
    if (options.csv_units) {
      simulator.log().WriteCsv(path.string(), HeaderWithUnits(prepared.columns()));
    } else {
      simulator.log().WriteCsv(path.string());
    }
  });
  if (graphics) graphics->Wait();
  for (const FigureSpec& spec : prepared.loaded().figures) {
    if (outcome.status != RunStatus::kOk || options.no_figures) break;
    write(spec.file, [&](const fs::path& path) {
      CreateOutputDirectory(path.parent_path());
      renderer::RenderPng(BuildFigure(spec, simulator.log()), path.string());
    });
  }
  if (const StepProfile* profile = simulator.step_profile();
      profile && outcome.status == RunStatus::kOk && !options.no_figures) {
    write(kStepProfileFigure, [&](const fs::path& path) {
      renderer::RenderPng(StepProfileFigure(*profile, prepared.loaded().name), path.string());
    });
  }
  outcome.kept.push_back("metrics.json");
  if (outcome.status != RunStatus::kOk || options.no_figures) {
    outcome.stale = FilesNotRewritten(dir, {outcome.kept.begin(), outcome.kept.end()});
  }
  WriteMetrics(MetricsJson(prepared, options.load, outcome), (dir / "metrics.json").string());
  return outcome;
}

std::string Summary(const std::string& name, const Simulator& simulator, const RunOutcome& outcome,
                    const fs::path& dir) {
  char seconds[32];
  std::snprintf(seconds, sizeof seconds, "%.3g s", outcome.wall_seconds);
  return name + ": " + std::to_string(simulator.stats().steps) + " steps, " + seconds + " -> " +
         (dir / "").string();
}

// Returns how the diagram's run ended; kError also for one that could not start.
RunStatus RunFile(const std::string& file, const RunOptions& options, const BlockRegistry& registry,
                  std::set<std::string>& names, RunWatch& watch, std::ostream& out,
                  std::ostream& err) {
  try {
    PreparedDiagram prepared(file, registry, options.load);
    const std::string& name = prepared.loaded().name;
    if (!options.no_figures) {
      const SimulatorConfig& config = prepared.loaded().config;
      CheckFigureLayouts(prepared.loaded().figures, config.start, config.stop);
    }
    CheckUniqueName(prepared.loaded(), names);
    if (options.load.seed && !options.study_seed) {
      const std::string warning =
          SetSeedsWarning(name, *options.load.seed, prepared.loaded().set_seeds);
      if (!warning.empty()) err << warning << '\n';
    }
    const fs::path dir = fs::path(options.output_dir) / name;
    CreateOutputDirectory(dir);
    const FolderLock lock(dir);
    prepared.simulator().EnableStepProfile(options.step_profile);
    // A run that will draw makes the graphics ready beside its simulation, not after it, for a
    // first figure of the size it will have.
    std::optional<renderer::GlPreload> graphics;
    if (!options.no_figures && !prepared.loaded().figures.empty()) {
      const FigureSpec& first = prepared.loaded().figures.front();
      graphics.emplace(first.width, first.height);
    } else if (!options.no_figures && options.step_profile) {
      graphics.emplace(kStepProfileFigureWidth, kStepProfileFigureHeight);
    }
    RunOutcome simulated =
        Simulate(prepared.simulator(), file, name, options.progress && !options.quiet, watch, err);
    const RunOutcome outcome =
        WriteOutputs(prepared, std::move(simulated), options, dir, graphics ? &*graphics : nullptr);
    if (outcome.status != RunStatus::kOk) {
      err << outcome.error << '\n';
      return outcome.status;
    }
    if (!options.quiet) out << Summary(name, prepared.simulator(), outcome, dir) << '\n';
    return RunStatus::kOk;
  } catch (const std::exception& error) {
    err << ErrorReport(error, file) << '\n';
    return RunStatus::kError;
  }
}

// `options` for the run of its study that it names: the study's diagram, with the run's values and
// seeds.
RunOptions StudyRunOptions(const RunOptions& options) {
  const StudyDefinition study = ParseStudy(XmlSource::Read(options.study)).definition;
  RunOptions run = options;
  run.study.clear();
  run.files = {study.diagram};
  run.load = StudyRunLoadOptions(StudyRun(study, options.study_index), options.load);
  run.study_seed = !options.load.seed;
  return run;
}

}  // namespace

int RunCommand(const RunOptions& options, const BlockRegistry& registry, std::ostream& out,
               std::ostream& err) {
  if (!options.study.empty()) {
    RunOptions run;
    try {
      run = StudyRunOptions(options);
    } catch (const std::exception& error) {
      err << ErrorReport(error, options.study) << '\n';
      return 1;
    }
    return RunCommand(run, registry, out, err);
  }
  const InterruptSignals signals;
  RunWatch watch(signals, options.timeout_seconds);
  std::set<std::string> names;
  bool ok = true;
  for (const std::string& file : options.files) {
    const RunStatus status = RunFile(file, options, registry, names, watch, out, err);
    // A signal also ends the runs not started yet; it may have come while files were written.
    if (watch.signal() != 0) return InterruptSignals::ExitCode(watch.signal());
    if (status == RunStatus::kTimeout) return kExitTimeout;
    ok = status == RunStatus::kOk && ok;
  }
  return ok ? 0 : 1;
}

}  // namespace blocksim
