#pragma once
// shard.json, which says what a shard folder (blocksim sweep --shard k/N) holds, so that a merge
// can check that its shards are one study, all there, each once and complete. Keys, in order:
//   study, study_file (as given to sweep), study_hash (FNV-1a-64 of the study file's bytes, 16
//   hex digits), diagram (its name), shard (k), shards (N), runs {begin, end}, run_count,
//   completed, interrupted, blocksim_version

#include <string>
#include <string_view>

#include "core/study/shard.h"

namespace blocksim {

struct ShardManifest {
  std::string study;
  std::string study_file;
  std::string study_hash;
  std::string diagram;
  int shard = 0;
  int shards = 1;
  RunRange runs;
  int run_count = 0;
  int completed = 0;  // the runs in the shard's runs.csv
  bool interrupted = false;
};

// The FNV-1a-64 of `bytes` as 16 lower-case hex digits: equal study files have equal hashes.
std::string StudyHash(std::string_view bytes);

void WriteShardManifest(const ShardManifest& manifest, const std::string& path);

// Throws Error naming `path` when it cannot be read or is not a shard.json.
ShardManifest ReadShardManifest(const std::string& path);

}  // namespace blocksim
