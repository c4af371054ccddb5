#pragma once
// Splitting a study's runs into n shards, for machines or processes that each run one. Shards
// are contiguous, [floor(k N / n), floor((k + 1) N / n)) for shard k of n and N runs: their
// sizes differ by at most one, together they hold every run once, and each shard's results are
// one block of the study's table. Contiguous rather than strided because a study's run cost
// hardly depends on its index (the solver's step is fixed), so striding would balance nothing.

namespace blocksim {

struct RunRange {
  int begin = 0;
  int end = 0;  // one past the last run
  int size() const { return end - begin; }
  bool operator==(const RunRange&) const = default;
};

// Throws blocksim::Error unless run_count >= 0, n >= 1 and 0 <= k < n. Shards past the runs
// (n > run_count) are empty.
RunRange Shard(int run_count, int k, int n);

}  // namespace blocksim
