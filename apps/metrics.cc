#include "apps/metrics.h"

#include <cmath>

#include "apps/version.h"
#include "core/base/atomic_file.h"

namespace blocksim {
namespace {

using Json = nlohmann::ordered_json;

Json RunFacts(const Simulator& simulator, const RunOutcome& outcome) {
  const SimulatorConfig& config = simulator.config();
  Json run;
  run["solver"] = config.solver;
  run["start"] = config.start;
  run["stop"] = config.stop;
  run["step"] = config.step;
  if (!IsFixedStep(config.solver)) {
    run["rtol"] = config.rtol;
    run["atol"] = config.atol;
  }
  run["end_time"] = simulator.time();
  const RunStats& stats = simulator.stats();
  run["steps"] = stats.steps;
  run["rejected_steps"] = stats.rejected_steps;
  run["events"] = stats.events;
  run["derivative_evaluations"] = stats.derivative_evaluations;
  run["wall_seconds"] = outcome.wall_seconds;
  return run;
}

Json Indices(const CompiledModel& model, const Simulator& simulator) {
  Json indices = Json::object();
  for (const CompiledModel::NamedIndex& index : model.PerformanceIndices()) {
    if (index.slot.width == 1) {
      indices[index.name] = simulator.SignalValue(index.slot);
      continue;
    }
    Json elements = Json::array();
    for (int e = 0; e < index.slot.width; ++e)
      elements.push_back(simulator.SignalValue(index.slot, e));
    indices[index.name] = std::move(elements);
  }
  return indices;
}

// Extremes ignore NaN samples; a column without a finite or infinite sample has null extremes.
Json SignalSummary(const SignalLog& log, size_t column) {
  std::optional<size_t> lowest, highest;
  for (size_t row = 0; row < log.rows(); ++row) {
    const double value = log.value(row, column);
    if (std::isnan(value)) continue;
    if (!lowest || value < log.value(*lowest, column)) lowest = row;
    if (!highest || value > log.value(*highest, column)) highest = row;
  }
  auto value_at = [&](std::optional<size_t> row) {
    return row ? Json(log.value(*row, column)) : Json();
  };
  auto time_at = [&](std::optional<size_t> row) { return row ? Json(log.times()[*row]) : Json(); };
  Json summary;
  summary["min"] = value_at(lowest);
  summary["min_time"] = time_at(lowest);
  summary["max"] = value_at(highest);
  summary["max_time"] = time_at(highest);
  summary["final"] = log.rows() ? Json(log.value(log.rows() - 1, column)) : Json();
  return summary;
}

}  // namespace

Json MetricsJson(const LoadedDiagram& loaded, const CompiledModel& model,
                 const Simulator& simulator, const RunOutcome& outcome) {
  Json metrics;
  metrics["diagram"] = loaded.name;
  metrics["file"] = loaded.path;
  metrics["blocksim_version"] = kBlocksimVersion;
  metrics["seed"] = loaded.seed;
  metrics["run"] = RunFacts(simulator, outcome);
  metrics["indices"] = Indices(model, simulator);
  Json signals = Json::object();
  const SignalLog& log = simulator.log();
  for (size_t column = 0; column < log.columns(); ++column) {
    signals[log.names()[column]] = SignalSummary(log, column);
  }
  metrics["signals"] = std::move(signals);
  if (!outcome.error.empty()) {
    metrics["error"] = outcome.error;
    metrics["error_time"] = outcome.error_time ? Json(*outcome.error_time) : Json();
  }
  return metrics;
}

void WriteMetrics(const nlohmann::ordered_json& metrics, const std::string& path) {
  WriteFileAtomically(path, [&](std::ostream& out) { out << metrics.dump(2) << '\n'; });
}

}  // namespace blocksim
