#include "apps/metrics.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <variant>

#include "apps/step_profile_output.h"
#include "apps/version.h"
#include "core/base/atomic_file.h"
#include "core/base/errors.h"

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
    run["max_step"] = config.max_step;
  }
  run["output_step"] = config.output_step;
  run["event_tolerance"] = config.event_tolerance;
  run["end_time"] = simulator.time();
  const RunStats& stats = simulator.stats();
  run["steps"] = stats.steps;
  run["rejected_steps"] = stats.rejected_steps;
  run["events"] = stats.events;
  run["derivative_evaluations"] = stats.derivative_evaluations;
  run["wall_seconds"] = outcome.wall_seconds;
  return run;
}

// The text a result came from, as it was loaded: two runs with equal hashes ran the same text.
std::string ContentHash(std::uint64_t hash) {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
  return std::string("fnv1a64:") + hex;
}

// Every seed a block was built with, given or derived from the run's seed.
Json BlockSeeds(const LoadedDiagram& loaded) {
  Json seeds = Json::object();
  for (const BlockInstance& block : loaded.blocks) {
    for (const auto& [name, value] : block.parameters.entries()) {
      if (const auto* seed = std::get_if<std::uint64_t>(&value)) {
        seeds[block.full_name + "." + name] = *seed;
      }
    }
  }
  return seeds;
}

// The seeds of `seeds` that the diagram sets, each with the --set name that changes it.
Json SetSeeds(const LoadedDiagram& loaded) {
  Json seeds = Json::object();
  for (const DiagramSetSeed& seed : loaded.set_seeds) seeds[seed.parameter] = seed.set_name;
  return seeds;
}

Json Overrides(const LoadOptions& options) {
  Json overrides = Json::object();
  Json set = Json::object();
  for (const auto& [name, value] : options.overrides) set[name] = value;  // the last one wins
  overrides["set"] = std::move(set);
  const SimulationOverrides& simulation = options.simulation;
  if (simulation.solver) overrides["solver"] = *simulation.solver;
  if (simulation.stop) overrides["stop"] = *simulation.stop;
  if (simulation.step) overrides["step"] = *simulation.step;
  if (simulation.rtol) overrides["rtol"] = *simulation.rtol;
  if (simulation.atol) overrides["atol"] = *simulation.atol;
  if (options.seed) overrides["seed"] = *options.seed;
  return overrides;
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
Json IndexUnits(const CompiledModel& model) {
  Json units = Json::object();
  for (const CompiledModel::NamedIndex& index : model.PerformanceIndices()) {
    units[index.name] = index.slot.unit;
  }
  return units;
}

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

Json MetricsJson(const PreparedDiagram& prepared, const LoadOptions& options,
                 const RunOutcome& outcome) {
  const LoadedDiagram& loaded = prepared.loaded();
  const Simulator& simulator = prepared.simulator();
  Json metrics;
  metrics["diagram"] = loaded.name;
  metrics["file"] = loaded.path;
  metrics["content_hash"] = ContentHash(loaded.content_hash);
  metrics["blocksim_version"] = kBlocksimVersion;
  metrics["status"] = StatusName(outcome.status);
  metrics["seed"] = loaded.seed;
  metrics["seeds"] = BlockSeeds(loaded);
  metrics["seeds_set_by_diagram"] = SetSeeds(loaded);
  metrics["overrides"] = Overrides(options);
  metrics["run"] = RunFacts(simulator, outcome);
  metrics["indices"] = Indices(prepared.model(), simulator);
  metrics["index_units"] = IndexUnits(prepared.model());
  Json signals = Json::object();
  const SignalLog& log = simulator.log();
  for (size_t column = 0; column < log.columns(); ++column) {
    Json summary = {{"unit", prepared.columns()[column].unit}};
    summary.update(SignalSummary(log, column));
    signals[log.names()[column]] = std::move(summary);
  }
  metrics["signals"] = std::move(signals);
  if (const StepProfile* profile = simulator.step_profile()) {
    metrics["step_profile"] = StepProfileJson(*profile, prepared.model(), simulator.config());
  }
  if (outcome.status != RunStatus::kOk) {
    metrics["error"] = outcome.error;
    metrics["error_time"] = outcome.error_time ? Json(*outcome.error_time) : Json();
    metrics["time_reached"] = simulator.time();
    metrics["kept"] = outcome.kept;
  }
  // Files this run did not rewrite: after a run that did not finish, or one without figures.
  if (!outcome.stale.empty()) metrics["stale"] = outcome.stale;
  return metrics;
}

void WriteMetrics(const nlohmann::ordered_json& metrics, const std::string& path) {
  WriteFileAtomically(path, [&](std::ostream& out) { out << metrics.dump(2) << '\n'; });
}

}  // namespace blocksim
