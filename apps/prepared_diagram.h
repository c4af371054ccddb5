#pragma once
// A diagram file loaded, compiled and checked, with a simulator ready to run it: what `validate`
// stops at and `run` starts from. Overrides (LoadOptions) are applied by the loader.

#include <set>
#include <string>
#include <vector>

#include "apps/logged_columns.h"
#include "core/block_registry.h"
#include "core/compiled_model.h"
#include "core/loader/loaded_diagram.h"
#include "core/simulator.h"

namespace blocksim {

// Not movable: the simulator refers to the model.
class PreparedDiagram {
 public:
  // Throws Error (naming file:line:column where the loader knows it) for anything that would
  // stop the diagram from running: load and compile errors, bad settings, unknown logged ports,
  // figure lines that refer to no logged signal, two logged columns of one name.
  PreparedDiagram(const std::string& path, const BlockRegistry& registry,
                  const LoadOptions& options);
  PreparedDiagram(const PreparedDiagram&) = delete;
  PreparedDiagram& operator=(const PreparedDiagram&) = delete;

  const LoadedDiagram& loaded() const { return loaded_; }
  const CompiledModel& model() const { return model_; }
  Simulator& simulator() { return simulator_; }
  const Simulator& simulator() const { return simulator_; }
  // The log's columns with their units and <signal>s.
  const std::vector<LoggedColumn>& columns() const { return columns_; }

 private:
  PreparedDiagram(LoadedFile file);

  LoadedDiagram loaded_;
  CompiledModel model_;
  Simulator simulator_;
  std::vector<LoggedColumn> columns_;
};

// Adds the diagram's name to `names`, the names of the diagrams one command runs: throws Error
// naming its file when another one has it, as both would write into one folder.
void CheckUniqueName(const LoadedDiagram& loaded, std::set<std::string>& names);

}  // namespace blocksim
