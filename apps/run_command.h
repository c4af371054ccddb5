#pragma once
// `blocksim run FILE...`: loads, compiles and simulates each diagram and writes, under
// DIR/<diagram name>/, signals.csv, metrics.json and the figures the diagram asks for.
// A run that does not finish (an error, SIGINT or SIGTERM, --timeout) still writes the signals
// logged up to where it stopped and a metrics.json with its "status" and "error", and no
// figures; a diagram that fails to load or compile touches no file. Every file is written
// atomically, and one folder is written by one run at a time (FolderLock).

#include <optional>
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
  LoadOptions load;         // --set, --seed, --solver, --stop, --step, --max-steps, --max-log-rows
  bool study_seed = false;  // load.seed is the study run's, not --seed
  bool no_figures = false;  // --no-figures: draw none (earlier ones are stale)
  bool quiet = false;       // print nothing but errors
  bool progress = false;    // draw a progress bar on `err` (unless quiet)
  std::optional<double> timeout_seconds;  // --timeout: the wall time each diagram may take
  bool csv_units = false;                 // --csv-units: "y [rad/s]" in signals.csv's header
  bool step_profile = false;              // --step-profile: apps/step_profile_output.h
};

// The exit status of a run stopped by --timeout, as timeout(1) reports it.
inline constexpr int kExitTimeout = 124;

// Runs every file, or the study's run (a failing one does not stop the others); prints a
// one-line summary per diagram to `out` unless quiet. Returns 1 if any diagram failed; after
// SIGINT or SIGTERM (which also skip the diagrams not started yet) 128 + the signal's number;
// after --timeout, kExitTimeout.
int RunCommand(const RunOptions& options, const BlockRegistry& registry, std::ostream& out,
               std::ostream& err);

}  // namespace blocksim
