#pragma once
// Chirp: a sine whose frequency sweeps linearly from f0 at t = 0 to f1 at t = sweep_time, and
// goes on at the same rate beyond.
//
//   y = amplitude sin(2 pi (f0 t + (f1 - f0) t^2 / (2 sweep_time)))
//
// the instantaneous frequency being f0 + (f1 - f0) t / sweep_time [Hz].
//
// Ports: output y (width 1).

#include "core/block.h"
#include "core/block_type.h"

namespace blocksim {

struct ChirpSettings {
  double amplitude = 1;
  double f0 = 0.1;          // [Hz]
  double f1 = 1;            // [Hz]
  double sweep_time = 100;  // [s]
};

class Chirp final : public Block {
 public:
  explicit Chirp(const ChirpSettings& settings);
  static BlockType Describe();

  void CalcOutput(int port, const Context& context, VectorRef output) const override;

 private:
  ChirpSettings settings_;
};

}  // namespace blocksim
