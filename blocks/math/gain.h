#pragma once
// Gain: multiplies its input by a constant, element by element.
//
//   y = k * u
//
// Ports: input u (width n, any unit) -> output y (width n, any unit; feedthrough from u).

#include "core/block.h"
#include "core/block_type.h"

namespace blocksim {

struct GainSettings {
  double k = 1;   // the gain
  int width = 1;  // n
};

class Gain final : public Block {
 public:
  explicit Gain(const GainSettings& settings);
  static BlockType Describe();

  double k() const { return settings_.k; }

  void CalcOutput(int port, const Context& context, VectorRef output) const override;

 private:
  GainSettings settings_;
  int u_;
};

}  // namespace blocksim
