#pragma once
// Builds the Diagram of a DiagramSource. A type="model" block becomes a subsystem: its
// parameters are evaluated for that instance and its own blocks are built the same way, so
// models nest, up to kMaxModelNesting levels. A model that includes itself, directly or through
// others, is an error that prints the chain.
//
// Overrides addressed to an instance ("nleso.omega0", "nleso/eso.w0": the instance's full name,
// '.', an attribute) replace that attribute of the instance's block element before it is
// evaluated, so they are expressions in the scope of the file that names the instance.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/block_registry.h"
#include "core/diagram.h"
#include "core/loader/diagram_source.h"
#include "core/loader/diagram_spec.h"
#include "core/loader/expression.h"
#include "core/loader/loaded_diagram.h"

namespace blocksim {

inline constexpr int kMaxModelNesting = 100;

// An override of one attribute of one instance, and whether the build has applied it.
struct InstanceOverride {
  std::string instance;   // "nleso/eso"
  std::string attribute;  // "w0"
  std::string text;       // an expression
  bool applied = false;
};

class DiagramBuilder {
 public:
  DiagramBuilder(const DiagramSource& source, const BlockRegistry& registry, std::uint64_t run_seed,
                 std::vector<InstanceOverride> overrides);

  // The diagram with values from `scope` (its file's parameters); appends every leaf to
  // instances(), depth first in file order. Throws Error for an override that names no
  // instance of the diagram.
  Diagram Build(const Scope& scope);

  std::vector<BlockInstance>& instances() { return instances_; }
  std::vector<DiagramSetSeed>& set_seeds() { return set_seeds_; }

 private:
  // `prefix` is the full name of the model instance being built plus '/', or empty.
  Diagram BuildFile(const DiagramSpec& spec, const Scope& scope, const std::string& prefix);
  // `model` is the file `block` names.
  void AddModelBlock(Diagram& diagram, const DiagramSpec& model, const BlockSpec& block,
                     const Scope& scope, const std::string& full_name);
  // `block` with the overrides addressed to `full_name` in place of its attributes.
  BlockSpec Overridden(const BlockSpec& block, const std::string& full_name);
  void CheckEveryOverrideApplied(const DiagramSpec& diagram) const;
  // The --set name that reaches argument `argument` of `block` (full name `full_name`), whose
  // value is `text`: that of the parameter `text` names in the file being built, if it names one.
  std::string SetName(const std::string& full_name, const std::string& argument,
                      const std::string& text) const;
  void RecordSetSeeds(const BlockSpec& block, const std::string& full_name);

  const DiagramSource& source_;
  const BlockRegistry& registry_;
  std::uint64_t run_seed_;
  std::vector<InstanceOverride> overrides_;
  std::vector<const DiagramSpec*> chain_;  // the files being built, outermost first
  std::vector<BlockInstance> instances_;
  std::vector<DiagramSetSeed> set_seeds_;
  // Per file being built: each of its parameters' --set names (SetName).
  std::vector<std::map<std::string, std::string>> set_names_;
};

}  // namespace blocksim
