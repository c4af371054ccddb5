#pragma once
// Clock: a source whose output is the simulation time.
//
//   y = t
//
// Ports: output y (width 1, s).

#include "core/block.h"
#include "core/block_registry.h"

namespace blocksim {

class Clock final : public Block {
 public:
  Clock();
  explicit Clock(const Parameters& parameters);
  static BlockType Describe();

  void CalcOutput(int port, const Context& context, VectorRef output) const override;
};

}  // namespace blocksim
