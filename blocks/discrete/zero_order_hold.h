#pragma once
// ZeroOrderHold: samples its input at sample hits and holds each sample until the next.
//
//   at each sample hit t_k = offset + k * period:  x = u(t_k)
//   y = x   (0 before the first hit)
//
// The sample is the block's discrete state and the output is that state alone (no feedthrough).
// At a hit the engine computes outputs, updates the discrete states of the blocks with a hit
// from the inputs at t_k, then computes outputs again, so y(t_k) = u(t_k) exactly.
//
// Ports: input u (width n, any unit) -> output y (width n, any unit; no feedthrough).

#include "core/block.h"
#include "core/block_type.h"

namespace blocksim {

struct ZeroOrderHoldSettings {
  double period = 0.1;  // [s]
  double offset = 0;    // [s]
  int width = 1;        // n
};

class ZeroOrderHold final : public Block {
 public:
  explicit ZeroOrderHold(const ZeroOrderHoldSettings& settings);
  static BlockType Describe();

  void CalcOutput(int port, const Context& context, VectorRef output) const override;
  void CalcDiscreteUpdate(const Context& context, VectorRef next_state) const override;

 private:
  int u_;
};

}  // namespace blocksim
