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
  // With a study file: instead of `files`, run `study_index` of the study, a run of its diagram
  // with the run's values and seeds (before `load`'s own --set and --seed, which still win).
  std::string study;
  int study_index = 0;
  std::string output_dir = "out";
  LoadOptions load;         // --set, --seed, --solver, --stop, --step
  bool no_figures = false;  // draw none (and remove those of an earlier run)
  bool quiet = false;       // print nothing but errors
  bool progress = false;    // draw a progress bar on `err` (unless quiet)
};

// Runs every file, or the study's run (a failing one does not stop the others); prints a
// one-line summary per diagram to `out` unless quiet. Returns 1 if any diagram failed.
int RunCommand(const RunOptions& options, const BlockRegistry& registry, std::ostream& out,
               std::ostream& err);

}  // namespace blocksim
