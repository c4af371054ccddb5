#pragma once
// Clock: a source whose output is the simulation time.
//
//   y = t
//
// Ports: output y (width 1, s).

#include "core/block.h"
#include "core/block_type.h"

namespace blocksim {

// The clock has no parameters.
struct ClockSettings {};

class Clock final : public Block {
 public:
  explicit Clock(const ClockSettings& settings = {});
  static BlockType Describe();

  void CalcOutput(int port, const Context& context, VectorRef output) const override;
};

}  // namespace blocksim
