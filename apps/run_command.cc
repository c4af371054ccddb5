#include "apps/run_command.h"

#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <optional>
#include <set>

#include "apps/error_report.h"
#include "apps/figure_builder.h"
#include "apps/metrics.h"
#include "apps/output_directory.h"
#include "apps/prepared_diagram.h"
#include "apps/progress_bar.h"
#include "apps/study_run_overrides.h"
#include "core/base/errors.h"
#include "core/loader/study_parser.h"
#include "core/study/study_runs.h"
#include "renderer/render.h"

namespace blocksim {
namespace {

namespace fs = std::filesystem;

RunOutcome Simulate(Simulator& simulator, const std::string& file, const std::string& name,
                    bool progress, std::ostream& err) {
  std::optional<ProgressBar> bar;
  if (progress) {
    bar.emplace(err, name, simulator.config().start, simulator.config().stop);
    simulator.SetProgressCallback([&](double time) { bar->Update(time); });
  }
  RunOutcome outcome;
  const auto start = std::chrono::steady_clock::now();
  try {
    outcome.wall_seconds = simulator.Run().wall_seconds;
    return outcome;
  } catch (const SimulationError& error) {
    outcome.error = ErrorReport(error, file);
    outcome.error_time = error.time();
  } catch (const std::exception& error) {
    outcome.error = ErrorReport(error, file);
  }
  outcome.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return outcome;
}

// A failed run, or one asked for no figures, draws none; figures of an earlier run would
// contradict its signals.csv and metrics.json.
void RemoveFigures(const std::vector<FigureSpec>& figures, const fs::path& dir) {
  for (const FigureSpec& figure : figures) {
    std::error_code ignored;
    fs::remove(dir / figure.file, ignored);
  }
}

void WriteOutputs(const PreparedDiagram& prepared, const RunOutcome& outcome, bool figures,
                  const fs::path& dir) {
  const Simulator& simulator = prepared.simulator();
  simulator.log().WriteCsv((dir / "signals.csv").string());
  WriteMetrics(MetricsJson(prepared.loaded(), prepared.model(), simulator, outcome),
               (dir / "metrics.json").string());
  if (!outcome.error.empty() || !figures) {
    RemoveFigures(prepared.loaded().figures, dir);
    return;
  }
  for (const FigureSpec& spec : prepared.loaded().figures) {
    const fs::path path = dir / spec.file;
    CreateOutputDirectory(path.parent_path());
    renderer::RenderPng(BuildFigure(spec, simulator.log()), path.string());
  }
}

std::string Summary(const std::string& name, const Simulator& simulator, const RunOutcome& outcome,
                    const fs::path& dir) {
  char seconds[32];
  std::snprintf(seconds, sizeof seconds, "%.3g s", outcome.wall_seconds);
  return name + ": " + std::to_string(simulator.stats().steps) + " steps, " + seconds + " -> " +
         (dir / "").string();
}

// Returns whether the diagram ran and every output was written.
bool RunFile(const std::string& file, const RunOptions& options, const BlockRegistry& registry,
             std::set<std::string>& names, std::ostream& out, std::ostream& err) {
  try {
    PreparedDiagram prepared(file, registry, options.load);
    const std::string& name = prepared.loaded().name;
    if (!names.insert(name).second) {
      throw Error({file}, "another diagram of this run is also named '" + name +
                              "'; their outputs would overwrite each other");
    }
    const fs::path dir = fs::path(options.output_dir) / name;
    CreateOutputDirectory(dir);
    const RunOutcome outcome =
        Simulate(prepared.simulator(), file, name, options.progress && !options.quiet, err);
    WriteOutputs(prepared, outcome, !options.no_figures, dir);
    if (!outcome.error.empty()) {
      err << outcome.error << '\n';
      return false;
    }
    if (!options.quiet) out << Summary(name, prepared.simulator(), outcome, dir) << '\n';
    return true;
  } catch (const std::exception& error) {
    err << ErrorReport(error, file) << '\n';
    return false;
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
  std::set<std::string> names;
  bool ok = true;
  for (const std::string& file : options.files) {
    ok = RunFile(file, options, registry, names, out, err) && ok;
  }
  return ok ? 0 : 1;
}

}  // namespace blocksim
