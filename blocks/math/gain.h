#pragma once
// Gain: multiplies its input by a constant, element by element.
//
//   y = k * u
//
// Ports: input u (width n, any unit) -> output y (width n, any unit; feedthrough from u).

#include "core/block.h"
#include "core/block_registry.h"

namespace blocksim {

class Gain final : public Block {
 public:
  explicit Gain(double k, int width = 1);
  // From parameters completed with their defaults (BlockRegistry::Make does that).
  explicit Gain(const Parameters& parameters);
  static BlockType Describe();

  double k() const { return k_; }

  void CalcOutput(int port, const Context& context, VectorRef output) const override;

 private:
  double k_;
};

}  // namespace blocksim
