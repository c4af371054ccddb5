#pragma once
// Mux: stacks its inputs into one vector, in order.
//
//   y = [u1; u2; ...; un]
//
// Ports: inputs u1 ... un (widths w_1 ... w_n, any unit) -> output y (width w_1 + ... + w_n, any
// unit; feedthrough from every input).

#include <vector>

#include "core/block.h"
#include "core/block_registry.h"

namespace blocksim {

class Mux final : public Block {
 public:
  // One width per input: {1, 2} stacks a scalar and a 2-vector.
  explicit Mux(std::vector<int> widths);
  // From parameters completed with their defaults (BlockRegistry::Make does that).
  explicit Mux(const Parameters& parameters);
  static BlockType Describe();

  void CalcOutput(int port, const Context& context, VectorRef output) const override;
};

}  // namespace blocksim
