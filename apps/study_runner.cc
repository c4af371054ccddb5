#include "apps/study_runner.h"

#include <exception>
#include <optional>

#include "apps/error_report.h"
#include "apps/kept_signals.h"
#include "core/loader/diagram_loader.h"

namespace blocksim {
namespace {

const BlockInstance* FindInstance(const LoadedDiagram& loaded, const std::string& full_name) {
  for (const BlockInstance& instance : loaded.blocks) {
    if (instance.full_name == full_name) return &instance;
  }
  return nullptr;
}

// Hands `run`'s block parameters that differ from the compiled ones to `state`. Returns false
// when one of them cannot change without a new compile.
bool Tune(const CompiledModel& model, const LoadedDiagram& run, RunState& state) {
  for (int leaf = 0; leaf < model.num_blocks(); ++leaf) {
    const BlockRecipe* recipe = model.recipe(leaf);
    const BlockInstance* instance = FindInstance(run, model.block_name(leaf));
    if (!recipe || !instance) return false;
    for (const auto& [name, value] : instance->parameters.entries()) {
      bool same = false;
      for (const auto& [compiled_name, compiled_value] : recipe->parameters.entries()) {
        if (compiled_name == name) same = compiled_value == value;
      }
      if (same) continue;
      try {
        state.SetParameter(model.block_name(leaf), name, value);
      } catch (const ParameterError&) {
        return false;  // structural, or a shape the compiled layout cannot hold
      }
    }
  }
  return true;
}

void Simulate(Simulator& simulator, const CompiledModel& model, const Keep* keep,
              StudyRunResult& result) {
  try {
    result.stats = simulator.Run();
  } catch (const std::exception& error) {
    result.error = ErrorReport(error, "");
  }
  result.end_time = simulator.time();
  for (const CompiledModel::NamedIndex& index : model.PerformanceIndices()) {
    result.indices.emplace_back(index.name, simulator.SignalValue(index.slot));
  }
  result.log = keep ? KeptSignals(simulator.log(), *keep) : simulator.log();
}

}  // namespace

StudyRunner::StudyRunner(const DiagramSource& source, const BlockRegistry& registry,
                         LoadOptions base)
    : StudyRunner(source, registry, base, LoadDiagram(source, registry, base)) {}

StudyRunner::StudyRunner(const DiagramSource& source, const BlockRegistry& registry,
                         LoadOptions base, LoadedFile file)
    : source_(source),
      registry_(registry),
      base_(std::move(base)),
      loaded_(std::move(file.loaded)),
      model_(CompileLoaded(std::move(file.diagram), loaded_)) {}

StudyRunResult StudyRunner::Run(const std::vector<std::pair<std::string, std::string>>& overrides,
                                std::optional<std::uint64_t> seed, const Keep* keep) const {
  StudyRunResult result;
  LoadOptions options = base_;
  options.overrides.insert(options.overrides.end(), overrides.begin(), overrides.end());
  if (seed) options.seed = seed;
  try {
    LoadedFile file = LoadDiagram(source_, registry_, options);
    Simulator shared(model_, file.loaded.config, file.loaded.logs);
    if (Tune(model_, file.loaded, shared.state())) {
      Simulate(shared, model_, keep, result);
      return result;
    }
    result.recompiled = true;
    const CompiledModel own = CompileLoaded(std::move(file.diagram), file.loaded);
    Simulator simulator(own, file.loaded.config, file.loaded.logs);
    Simulate(simulator, own, keep, result);
  } catch (const std::exception& error) {
    result.error = ErrorReport(error, source_.diagram().path);
  }
  return result;
}

}  // namespace blocksim
