#pragma once
// Integrator: integrates its input, element by element, from an initial value.
//
//   dx/dt = u,   x(0) = x0,   y = x
//
// The output is the state alone, so an integrator breaks every algebraic loop it sits in.
//
// Ports: input u (width n, any unit) -> output y (width n, any unit; no feedthrough).

#include "core/block.h"
#include "core/block_registry.h"

namespace blocksim {

class Integrator final : public Block {
 public:
  explicit Integrator(Eigen::VectorXd x0);
  // A width-wide integrator starting at x0 in every element.
  explicit Integrator(double x0 = 0, int width = 1);
  // From parameters completed with their defaults (BlockRegistry::Make does that).
  explicit Integrator(const Parameters& parameters);
  static BlockType Describe();

  void CalcOutput(int port, const Context& context, VectorRef output) const override;
  void CalcDerivatives(const Context& context, VectorRef derivatives) const override;
};

}  // namespace blocksim
