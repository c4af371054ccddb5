#pragma once
// Demux: splits one vector into consecutive pieces, in order.
//
//   [y1; y2; ...; yn] = u
//
// Ports: input u (width w_1 + ... + w_n, any unit) -> outputs y1 ... yn (widths w_1 ... w_n, any
// unit; each with feedthrough from u).

#include <vector>

#include "core/block.h"
#include "core/block_type.h"

namespace blocksim {

struct DemuxSettings {
  // One width per output: {1, 2} splits a 3-vector into a scalar and a 2-vector.
  std::vector<double> widths = {1, 1};
};

class Demux final : public Block {
 public:
  explicit Demux(const DemuxSettings& settings);
  static BlockType Describe();

  void CalcOutput(int port, const Context& context, VectorRef output) const override;

 private:
  std::vector<int> offsets_;  // where each output starts in u
  int u_;
};

}  // namespace blocksim
