#pragma once
// Sine: a sinusoidal source.
//
//   y = amplitude * sin(frequency * t + phase) + bias
//
// Ports: output y (width 1, any unit).

#include "core/block.h"
#include "core/block_type.h"

namespace blocksim {

struct SineSettings {
  double amplitude = 1;
  double frequency = 1;  // angular [rad/s]
  double phase = 0;      // [rad]
  double bias = 0;
};

class Sine final : public Block {
 public:
  explicit Sine(const SineSettings& settings);
  static BlockType Describe();

  void CalcOutput(int port, const Context& context, VectorRef output) const override;

 private:
  SineSettings settings_;
};

}  // namespace blocksim
