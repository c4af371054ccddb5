#include "core/block_type.h"

namespace blocksim {

const char* ToString(BlockCategory category) {
  switch (category) {
    case BlockCategory::kSources: return "sources";
    case BlockCategory::kMath: return "math";
    case BlockCategory::kNonlinear: return "nonlinear";
    case BlockCategory::kDiscrete: return "discrete";
    case BlockCategory::kAdrc: return "adrc";
    case BlockCategory::kPlants: return "plants";
    case BlockCategory::kIndices: return "indices";
  }
  return "?";
}

const std::vector<BlockCategory>& AllBlockCategories() {
  static const std::vector<BlockCategory> all = {
      BlockCategory::kSources, BlockCategory::kMath,   BlockCategory::kNonlinear,
      BlockCategory::kDiscrete, BlockCategory::kAdrc, BlockCategory::kPlants,
      BlockCategory::kIndices};
  return all;
}

}  // namespace blocksim
