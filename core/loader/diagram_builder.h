#pragma once
// Builds the Diagram a spec describes. A type="model" block becomes a subsystem: its model file
// (found relative to the file that names it) is read once per load, its parameters are
// evaluated for that instance, and its own blocks are built the same way, so models nest. A
// model that includes itself, directly or through others, is an error that prints the chain.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/block_registry.h"
#include "core/diagram.h"
#include "core/loader/diagram_spec.h"
#include "core/loader/expression.h"

namespace blocksim {

class DiagramBuilder {
 public:
  DiagramBuilder(const BlockRegistry& registry, std::uint64_t run_seed);

  // The diagram of `spec` (a diagram file) with values from `scope`; appends every leaf to
  // instances(), depth first in file order.
  Diagram Build(const DiagramSpec& spec, const Scope& scope);

  std::vector<BlockInstance>& instances() { return instances_; }

 private:
  struct Include {
    std::string key;      // the canonical path, to recognise a file reached by another path
    std::string display;  // the path as messages show it
  };

  // `prefix` is the full name of the model instance being built plus '/', or empty.
  Diagram BuildFile(const DiagramSpec& spec, const Scope& scope, const std::string& prefix);
  void AddModelBlock(Diagram& diagram, const DiagramSpec& including, const BlockSpec& block,
                     const Scope& scope, const std::string& full_name);
  const DiagramSpec& LoadModel(const DiagramSpec& including, const BlockSpec& block,
                               const std::string& full_name, Include& include);

  const BlockRegistry& registry_;
  std::uint64_t run_seed_;
  std::vector<Include> chain_;                 // the files being built, outermost first
  std::map<std::string, DiagramSpec> models_;  // by canonical path
  std::vector<BlockInstance> instances_;
};

}  // namespace blocksim
