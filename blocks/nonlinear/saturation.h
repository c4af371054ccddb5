#pragma once
// Saturation: the limiter, clipping its input to [lower, upper] element by element (the drive's
// +-12 V voltage limit, for instance).
//
//   y = upper   if u > upper
//   y = lower   if u < lower
//   y = u       otherwise
//
// Each element has two zero crossings, g_(2i) = u_i - upper and g_(2i+1) = u_i - lower, and the
// branch is chosen from their modes (held since the start of the major step): upper if the
// first is +1, lower if the second is -1, u otherwise. The output is therefore continuous in u
// within a step, and the engine moves the switch to the located crossing.
//
// Ports: input u (width n, any unit) -> output y (width n, any unit; feedthrough from u).

#include "core/block.h"
#include "core/block_registry.h"

namespace blocksim {

class Saturation final : public Block {
 public:
  // Requires lower < upper; either may be infinite for a one-sided limit.
  Saturation(double lower, double upper, int width = 1);
  // From parameters completed with their defaults (BlockRegistry::Make does that).
  explicit Saturation(const Parameters& parameters);
  static BlockType Describe();

  void CalcOutput(int port, const Context& context, VectorRef output) const override;
  void CalcZeroCrossings(const Context& context, VectorRef functions) const override;

 private:
  double lower_;
  double upper_;
};

}  // namespace blocksim
