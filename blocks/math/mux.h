#pragma once
// Mux: stacks its inputs into one vector, in order.
//
//   y = [u1; u2; ...; un]
//
// Ports: inputs u1 ... un (widths w_1 ... w_n, any unit) -> output y (width w_1 + ... + w_n, any
// unit; feedthrough from every input).

#include <vector>

#include "core/block.h"
#include "core/block_type.h"

namespace blocksim {

struct MuxSettings {
  // One width per input: {1, 2} stacks a scalar and a 2-vector.
  std::vector<double> widths = {1, 1};
};

class Mux final : public Block {
 public:
  explicit Mux(const MuxSettings& settings);
  static BlockType Describe();

  void CalcOutput(int port, const Context& context, VectorRef output) const override;

 private:
  std::vector<int> inputs_;  // u1 ... un, in stacking order
};

}  // namespace blocksim
