#pragma once
// Shared by the engine tests: build blocks by type name from the standard registry, and run a
// diagram to a log in one call.

#include <string>
#include <vector>

#include "blocks/standard_blocks.h"
#include "core/compiled_model.h"
#include "core/simulator.h"

namespace blocksim::testing {

// With its recipe, so that a run may tune it.
inline Block& AddBlock(Diagram& diagram, const std::string& name, const std::string& type,
                       const Parameters& parameters = {}) {
  BlockRegistry::Made made = StandardBlocks().MakeWithRecipe(type, parameters);
  return diagram.Add(name, std::move(made.block), std::move(made.recipe));
}

struct RunResult {
  SignalLog log;
  RunStats stats;
};

inline RunResult RunDiagram(Diagram diagram, const SimulatorConfig& config,
                            std::vector<LogRequest> logs) {
  CompiledModel model = CompiledModel::Compile(std::move(diagram));
  Simulator simulator(model, config, std::move(logs));
  RunStats stats = simulator.Run();
  return {simulator.log(), stats};
}

// The last logged value of a column.
inline double FinalValue(const SignalLog& log, const std::string& column) {
  return log.value(log.rows() - 1, log.FindColumn(column));
}

}  // namespace blocksim::testing
