#pragma once
// How a leaf block was made: its type and its complete parameters. A run rebuilds the leaf from
// its recipe with other values of its tunable parameters, so a sweep changes a gain without a
// new compile. A block built in C++ without the registry has no recipe and cannot be tuned.

#include <memory>

#include "core/block_type.h"
#include "core/parameters.h"

namespace blocksim {

struct BlockRecipe {
  std::shared_ptr<const BlockType> type;
  Parameters parameters;  // complete: every parameter of the type, defaults filled in
};

}  // namespace blocksim
