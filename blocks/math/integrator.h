#pragma once
// Integrator: integrates its input, element by element, from an initial value.
//
//   dx/dt = u,   x(0) = x0,   y = x
//
// The output is the state alone, so an integrator breaks every algebraic loop it sits in.
//
// Ports: input u (width n, any unit) -> output y (width n, any unit; no feedthrough).

#include <vector>

#include "core/block.h"
#include "core/block_type.h"

namespace blocksim {

struct IntegratorSettings {
  std::vector<double> x0 = {0};  // one value for every element, or one per element
  int width = 1;                 // n
};

class Integrator final : public Block {
 public:
  explicit Integrator(const IntegratorSettings& settings);
  static BlockType Describe();

  void CalcOutput(int port, const Context& context, VectorRef output) const override;
  void CalcDerivatives(const Context& context, VectorRef derivatives) const override;

 private:
  int u_;
};

}  // namespace blocksim
