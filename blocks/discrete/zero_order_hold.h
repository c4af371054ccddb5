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
#include "core/block_registry.h"

namespace blocksim {

class ZeroOrderHold final : public Block {
 public:
  explicit ZeroOrderHold(double period, double offset = 0, int width = 1);
  // From parameters completed with their defaults (BlockRegistry::Make does that).
  explicit ZeroOrderHold(const Parameters& parameters);
  static BlockType Describe();

  void CalcOutput(int port, const Context& context, VectorRef output) const override;
  void CalcDiscreteUpdate(const Context& context, VectorRef next_state) const override;
};

}  // namespace blocksim
