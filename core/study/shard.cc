#include "core/study/shard.h"

#include <cstdint>
#include <string>

#include "core/base/errors.h"

namespace blocksim {

RunRange Shard(int run_count, int k, int n) {
  if (run_count < 0 || n < 1 || k < 0 || k >= n) {
    throw Error({}, "no shard " + std::to_string(k) + " of " + std::to_string(n) + " for " +
                        std::to_string(run_count) +
                        " runs: shards are numbered 0 to n - 1, n >= 1");
  }
  const auto edge = [&](int i) {
    return static_cast<int>(static_cast<std::int64_t>(i) * run_count / n);
  };
  return {edge(k), edge(k + 1)};
}

}  // namespace blocksim
