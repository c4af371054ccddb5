#pragma once
// RateLimiter: follows its input with a bounded rate of change.
//
//   y(t) = y_k + clamp(u(t) - y_k, falling (t - t_k), rising (t - t_k))
//
// where (t_k, y_k) is the output at the last major step (y = u at the first). Between major
// steps y is continuous in u and t; it follows u exactly while u's rate stays inside
// [falling, rising], and ramps at the limit otherwise, as a drive's reference limiter does. The
// last major step's (t_k, y_k) is the block's memory, kept in its workspace. A jump of u at a
// major step t_(k+1) (a Step) moves y by up to rising (t_(k+1) - t_k) at once: the limiter
// cannot tell where in the step the jump was.
//
// Ports: input u (width 1) -> output y (width 1; feedthrough from u).

#include "blocks/workspace_block.h"
#include "core/block_type.h"

namespace blocksim {

struct RateLimiterSettings {
  double rising = 1;    // [1/s] the largest rate, positive
  double falling = -1;  // [1/s] the smallest rate, negative
};

class RateLimiter final : public WorkspaceBlock {
 public:
  explicit RateLimiter(const RateLimiterSettings& settings);
  static BlockType Describe();

  void CalcOutput(int port, const Context& context, VectorRef output) const override;
  bool AdvanceMajorStep(const Context& context) const override;

 private:
  double Limited(const Context& context) const;

  RateLimiterSettings settings_;
  int u_;
};

}  // namespace blocksim
