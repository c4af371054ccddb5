#pragma once
// `blocksim blocks [TYPE] [--markdown]`: the block reference on the terminal.

#include <ostream>
#include <string>

#include "core/block_registry.h"

namespace blocksim {

struct BlocksOptions {
  std::string type;  // empty: every type
  bool markdown = false;
};

// Returns the exit code: 0, or 1 for an unknown type.
int BlocksCommand(const BlocksOptions& options, const BlockRegistry& registry, std::ostream& out,
                  std::ostream& err);

}  // namespace blocksim
