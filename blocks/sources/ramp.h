#pragma once
// Ramp: a source that holds its initial output until a start time, then rises with a slope.
//
//   y = initial                          for t < start
//   y = initial + slope * (t - start)    for t >= start
//
// The kink is a zero crossing g = t - start whose mode (held since the start of the major step)
// picks the branch: -1 gives the flat part, 0 or +1 the sloped part. NextTimeEvent makes a major
// step land on the start time, so no step integrates across the kink.
//
// Ports: output y (width 1, any unit).

#include "core/block.h"
#include "core/block_type.h"

namespace blocksim {

struct RampSettings {
  double start = 0;    // [s]
  double slope = 1;    // [1/s], output units per second
  double initial = 0;  // the output before the start
};

class Ramp final : public Block {
 public:
  explicit Ramp(const RampSettings& settings);
  static BlockType Describe();

  void CalcOutput(int port, const Context& context, VectorRef output) const override;
  void CalcZeroCrossings(const Context& context, VectorRef functions) const override;
  double NextTimeEvent(double time) const override;

 private:
  RampSettings settings_;
};

}  // namespace blocksim
