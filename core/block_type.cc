#include "core/block_type.h"

#include "core/base/errors.h"
#include "core/base/join_names.h"

namespace blocksim {

const ParameterSpec* BlockType::FindParameter(const std::string& parameter) const {
  for (const ParameterSpec& spec : parameters) {
    if (spec.name == parameter) return &spec;
  }
  return nullptr;
}

const ParameterSpec& BlockType::Parameter(const std::string& parameter) const {
  if (const ParameterSpec* spec = FindParameter(parameter)) return *spec;
  throw ParameterError(parameter, name + " has no parameter '" + parameter + "' (its parameters: " +
                                      JoinNames(parameters, &ParameterSpec::name) + ")");
}

const char* ToString(BlockCategory category) {
  switch (category) {
    case BlockCategory::kSources:
      return "sources";
    case BlockCategory::kMath:
      return "math";
    case BlockCategory::kNonlinear:
      return "nonlinear";
    case BlockCategory::kTables:
      return "tables";
    case BlockCategory::kDiscrete:
      return "discrete";
    case BlockCategory::kAdrc:
      return "adrc";
    case BlockCategory::kPlants:
      return "plants";
    case BlockCategory::kIndices:
      return "indices";
  }
  return "?";
}

const std::vector<BlockCategory>& AllBlockCategories() {
  static const std::vector<BlockCategory> all = {
      BlockCategory::kSources, BlockCategory::kMath,     BlockCategory::kNonlinear,
      BlockCategory::kTables,  BlockCategory::kDiscrete, BlockCategory::kAdrc,
      BlockCategory::kPlants,  BlockCategory::kIndices};
  return all;
}

}  // namespace blocksim
