#pragma once
// Demux: splits one vector into consecutive pieces, in order.
//
//   [y1; y2; ...; yn] = u
//
// Ports: input u (width w_1 + ... + w_n, any unit) -> outputs y1 ... yn (widths w_1 ... w_n, any
// unit; each with feedthrough from u).

#include <vector>

#include "core/block.h"
#include "core/block_registry.h"

namespace blocksim {

class Demux final : public Block {
 public:
  // One width per output: {1, 2} splits a 3-vector into a scalar and a 2-vector.
  explicit Demux(std::vector<int> widths);
  // From parameters completed with their defaults (BlockRegistry::Make does that).
  explicit Demux(const Parameters& parameters);
  static BlockType Describe();

  void CalcOutput(int port, const Context& context, VectorRef output) const override;

 private:
  std::vector<int> offsets_;  // where each output starts in u
};

}  // namespace blocksim
