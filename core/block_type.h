#pragma once
// A block type as the registry knows it: its name, category, documentation, parameter
// specifications and how to build a block from checked parameters.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/block.h"
#include "core/parameter_table.h"
#include "core/parameters.h"

namespace blocksim {

// The theme a block belongs to; each has a folder of blocks/ of the same name.
enum class BlockCategory {
  kSources,
  kMath,
  kNonlinear,
  kTables,
  kDiscrete,
  kAdrc,
  kPlants,
  kIndices
};

// "sources", "math", ...: the folder name, as listings and docs show it.
const char* ToString(BlockCategory category);
// Every category, in the order listings and docs show them.
const std::vector<BlockCategory>& AllBlockCategories();

struct BlockType {
  std::string name;  // "PmdcMotor"
  BlockCategory category = BlockCategory::kMath;
  std::string summary;    // one line
  std::string equations;  // the equations the block implements, as plain text
  std::vector<ParameterSpec> parameters;
  // Builds the block from parameters that the registry has checked and completed with defaults.
  std::function<std::unique_ptr<Block>(const Parameters&)> make;
  // Values for the required parameters that make a working block: the docs show them and the
  // tests that run every registered type build it from them.
  Parameters example;

  // The parameter's specification, or nullptr.
  const ParameterSpec* FindParameter(const std::string& parameter) const;
  // The same; throws ParameterError "<type> has no parameter 'x' (its parameters: ...)".
  const ParameterSpec& Parameter(const std::string& parameter) const;
};

// The type of block `B`, which is constructed from the settings `table` reads.
// `table` must outlive the type (a function-local static, as every block keeps it).
template <class B, class Settings>
BlockType DescribeBlock(const ParameterTable<Settings>& table, BlockCategory category,
                        std::string summary, std::string equations, Parameters example = {}) {
  return {
      table.block_type(),
      category,
      std::move(summary),
      std::move(equations),
      table.Specs(),
      [&table](const Parameters& complete) { return std::make_unique<B>(table.Read(complete)); },
      std::move(example)};
}

}  // namespace blocksim
