#pragma once
// metrics.json: what one run of a diagram measured, and what it ran. Keys, in order:
//   diagram, file, content_hash ("fnv1a64:" and 16 hex digits of the file's bytes),
//   blocksim_version, status ("ok", "error", "interrupted" or "timeout"),
//   seed, seeds {"block.parameter": seed} of every seed parameter of a block,
//   seeds_set_by_diagram {"block.parameter": the --set name that changes it} of the seeds the
//         diagram sets (the others are derived from seed),
//   overrides {set: {name: value}, solver, stop, step, rtol, atol, seed} of the command line,
//             as given,
//   run      {solver, start, stop, step, [rtol, atol, max_step,] output_step, event_tolerance,
//             end_time, steps, rejected_steps, events, derivative_evaluations, wall_seconds}
//   indices  {name: final value} of every output declared a performance index, named as
//            CompiledModel::PerformanceIndices names them (an array for a vector),
//   index_units {name: unit},
//   signals  {column: {unit, min, min_time, max, max_time, final}} for every logged column,
//   step_profile (with --step-profile only; apps/step_profile_output.h),
// and only when the run did not finish:
//   error, error_time (a simulation error's time, else null), time_reached,
//   kept  the files this run wrote (signals.csv up to time_reached, and metrics.json),
//   stale the files in the run's folder that earlier runs left and this one did not rewrite
//         (figures above all: they show a run that is not this one).
// A run that did not finish reports the counts up to where it stopped.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "apps/prepared_diagram.h"
#include "apps/run_watch.h"

namespace blocksim {

struct RunOutcome {
  RunStatus status = RunStatus::kOk;
  double wall_seconds = 0;
  std::string error;  // why the run did not finish; empty when it did
  std::optional<double> error_time;
  // Files relative to the run's folder: those this run wrote, and (when it did not finish)
  // those earlier runs left that it did not rewrite.
  std::vector<std::string> kept;
  std::vector<std::string> stale;
};

nlohmann::ordered_json MetricsJson(const PreparedDiagram& prepared, const LoadOptions& options,
                                   const RunOutcome& outcome);

// Writes `metrics` as indented JSON, atomically.
void WriteMetrics(const nlohmann::ordered_json& metrics, const std::string& path);

}  // namespace blocksim
