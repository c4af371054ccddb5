#pragma once
// `blocksim merge SHARD_DIR...`: joins the shard folders of `blocksim sweep --shard k/N` into
// DIR/<study name>/, writing the same files, byte for byte, as one unsharded sweep of the study.
// The shards must be of one study file (the hash in their shard.json, which must also be the
// hash of that file now), split into the same N, every shard 0 to N-1 given once and complete.
// Each shard's rows must be exactly its runs, with the values and seeds the study gives them.

#include <ostream>
#include <string>
#include <vector>

namespace blocksim {

struct MergeOptions {
  std::vector<std::string> shard_dirs;
  std::string output_dir = "out";
  bool quiet = false;  // print nothing but errors
};

// Returns 0 when merged and every run had finished, 1 when a run had failed (the merge is still
// written) or the shards cannot be merged (nothing is written).
int MergeCommand(const MergeOptions& options, std::ostream& out, std::ostream& err);

}  // namespace blocksim
