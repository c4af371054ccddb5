#pragma once
// Step: a source that switches from one level to another at a given time.
//
//   y = before   for t < time
//   y = after    for t >= time
//
// The switch is a zero crossing g = t - time and the output is taken from its mode (the sign of g
// held since the start of the major step: -1 gives before, 0 or +1 gives after), so the solver
// never integrates across the jump; NextTimeEvent makes a major step land exactly on the switch.
//
// Ports: output y (width 1, any unit).

#include "core/block.h"
#include "core/block_type.h"

namespace blocksim {

struct StepSettings {
  double time = 1;  // [s]
  double before = 0;
  double after = 1;
};

class Step final : public Block {
 public:
  explicit Step(const StepSettings& settings);
  static BlockType Describe();

  void CalcOutput(int port, const Context& context, VectorRef output) const override;
  void CalcZeroCrossings(const Context& context, VectorRef functions) const override;
  double NextTimeEvent(double time) const override;

 private:
  StepSettings settings_;
};

}  // namespace blocksim
