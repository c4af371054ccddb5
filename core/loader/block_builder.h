#pragma once
// Builds one leaf block from its <block> element. Each attribute becomes a parameter of the
// kind its type declares: numbers, integers and vectors are expressions over the file's
// parameters, text is taken literally, and a relative path (a text the type marks as one) is
// taken from `folder`, the folder of the file that holds the element. A `seed` parameter left unset
// gets a seed derived from the run's (seed.h). The registry then checks and completes the
// parameters and makes the block.

#include <cstdint>
#include <memory>
#include <string>

#include "core/block_registry.h"
#include "core/loader/diagram_spec.h"
#include "core/loader/expression.h"
#include "core/loader/loaded_diagram.h"

namespace blocksim {

struct BuiltBlock {
  std::unique_ptr<Block> block;
  BlockRecipe recipe;
  BlockInstance instance;
};

// Every error is reported at the block's element and names the block by its full name: an
// unknown type (with the closest registered name), an unknown or missing parameter, a value
// that does not evaluate or has the wrong kind, and whatever the block's constructor rejects.
BuiltBlock BuildBlock(const BlockSpec& spec, const std::string& full_name, const Scope& scope,
                      const BlockRegistry& registry, std::uint64_t run_seed,
                      const std::string& folder);

}  // namespace blocksim
