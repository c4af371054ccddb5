#pragma once
// Sine: a sinusoidal source.
//
//   y = amplitude * sin(frequency * t + phase) + bias
//
// Ports: output y (width 1, any unit).

#include "core/block.h"
#include "core/block_registry.h"

namespace blocksim {

class Sine final : public Block {
 public:
  // `frequency` is angular [rad/s], `phase` in rad.
  Sine(double amplitude, double frequency, double phase = 0, double bias = 0);
  // From parameters completed with their defaults (BlockRegistry::Make does that).
  explicit Sine(const Parameters& parameters);
  static BlockType Describe();

  void CalcOutput(int port, const Context& context, VectorRef output) const override;

 private:
  double amplitude_;
  double frequency_;
  double phase_;
  double bias_;
};

}  // namespace blocksim
