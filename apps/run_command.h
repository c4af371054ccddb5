#pragma once
// `blocksim run FILE...`: loads, compiles and simulates each diagram and writes, under
// DIR/<diagram name>/, signals.csv, metrics.json and the figures the diagram asks for.
// A run that fails part-way still writes the signals logged up to the failure and a
// metrics.json with "error", and no figures; every file is written atomically.

#include <ostream>
#include <string>
#include <vector>

#include "core/block_registry.h"
#include "core/loader/loaded_diagram.h"

namespace blocksim {

struct RunOptions {
  std::vector<std::string> files;
  std::string output_dir = "out";
  LoadOptions load;  // --set, --seed, --solver, --stop, --step
  bool quiet = false;     // print nothing but errors
  bool progress = false;  // draw a progress bar on `err` (unless quiet)
};

// Runs every file (a failing one does not stop the others); prints a one-line summary per
// diagram to `out` unless quiet. Returns 1 if any diagram failed.
int RunCommand(const RunOptions& options, const BlockRegistry& registry, std::ostream& out,
               std::ostream& err);

}  // namespace blocksim
