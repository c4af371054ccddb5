#pragma once
// `blocksim sweep STUDY`: runs a study's runs (docs/study-format.md) on a pool of threads that
// share one compiled model, and writes DIR/<study name>/runs.csv, summary.json and
// signals/run-<k>.csv (sweep_outputs.h). With a shard, only the shard's runs, into
// DIR/<study name>/shard-<k>-of-<N>/ with a shard.json and no summary, for `blocksim merge`.
// A failed run is recorded in runs.csv and does not stop the others. SIGINT or SIGTERM stops
// the sweep after the runs in flight, which are written with "interrupted" marked. One folder is
// written by one sweep at a time (FolderLock): a second sweep into it fails at once.

#include <optional>
#include <ostream>
#include <string>

#include "core/block_registry.h"
#include "core/run_limits.h"

namespace blocksim {

struct ShardChoice {
  int shard = 0;   // k, from 0
  int shards = 1;  // N
};

struct SweepOptions {
  std::string study;
  std::string output_dir = "out";
  int threads = 0;  // 0: one per hardware thread
  std::optional<ShardChoice> shard;
  bool quiet = false;     // print nothing but errors
  bool progress = false;  // draw a progress bar on `err` (unless quiet)
  RunLimits limits;       // --max-steps, --max-log-rows, for every run
};

// Returns 0 when every run finished, 1 when one failed or the study could not be run, and
// 128 + the signal's number when interrupted.
int SweepCommand(const SweepOptions& options, const BlockRegistry& registry, std::ostream& out,
                 std::ostream& err);

}  // namespace blocksim
