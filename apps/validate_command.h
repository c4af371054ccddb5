#pragma once
// `blocksim validate FILE...`: loads and compiles each diagram and checks its logged signals and
// figures, without running it.

#include <ostream>
#include <string>
#include <vector>

#include "core/block_registry.h"
#include "core/run_limits.h"

namespace blocksim {

struct ValidateOptions {
  std::vector<std::string> files;
  RunLimits limits;  // those `run` will apply
};

// Prints "FILE: ok" per valid diagram to `out` and the errors to `err`; returns 1 if any failed.
int ValidateCommand(const ValidateOptions& options, const BlockRegistry& registry,
                    std::ostream& out, std::ostream& err);

}  // namespace blocksim
