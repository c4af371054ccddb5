#pragma once
// metrics.json: what one run of a diagram measured. Keys, in order:
//   diagram, file, blocksim_version, seed,
//   run      {solver, start, stop, step, [rtol, atol,] end_time, steps, rejected_steps, events,
//             derivative_evaluations, wall_seconds}
//   indices  {name: final value} of every output declared a performance index, named as
//            CompiledModel::PerformanceIndices names them (an array for a vector),
//   signals  {column: {min, min_time, max, max_time, final}} for every logged column,
//   error, error_time   only when the run failed part-way.
// A failed run reports the counts up to the failure.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "core/loader/loaded_diagram.h"
#include "core/simulator.h"

namespace blocksim {

struct RunOutcome {
  double wall_seconds = 0;
  std::string error;  // empty on success
  std::optional<double> error_time;
};

nlohmann::ordered_json MetricsJson(const LoadedDiagram& loaded, const CompiledModel& model,
                                   const Simulator& simulator, const RunOutcome& outcome);

// Writes `metrics` as indented JSON, atomically.
void WriteMetrics(const nlohmann::ordered_json& metrics, const std::string& path);

}  // namespace blocksim
