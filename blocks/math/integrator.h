#pragma once
// Integrator: integrates its input, element by element, from an initial value; optionally reset
// by a trigger and held within limits.
//
//   dx/dt = u,   x(0) = x0,   y = x
//
// Reset (reset = rising, falling or either; blocks/math/reset_crossing.h): when the trigger
// input r crosses zero in that direction, x jumps to the reset value, x0 or the input xr
// (reset_value = input), clipped to the limits, at the located crossing.
//
// Limits (lower, upper; infinite by default): x stays in [lower, upper]. On reaching upper
// (crossing g = x - upper) x is held there with dx/dt = 0 while u > 0, and leaves as soon as u
// turns negative (crossing g = u); likewise at lower with u < 0. A held element is set exactly to
// its limit by the reset map, so an overshoot of one event tolerance does not accumulate.
//
// The output is the state alone, so an integrator breaks every algebraic loop it sits in; the
// reset inputs are read only at an event, so they do not feed through either: a ball's
// velocity integrator may take -e * v, its own output, as reset value.
//
// Ports: input u (width n, any unit), with a reset: input reset (width 1), with reset_value =
// input: input xr (width n) -> output y (width n, any unit; no feedthrough).

#include <string>
#include <vector>

#include "blocks/math/reset_crossing.h"
#include "core/block.h"
#include "core/block_type.h"

namespace blocksim {

struct IntegratorSettings {
  std::vector<double> x0 = {0};    // one value for every element, or one per element
  int width = 1;                   // n
  std::string reset = "none";      // none, rising, falling or either
  std::string reset_value = "x0";  // x0 (the parameter) or input (port xr)
  double lower = -kNever;          // lower <= x0 <= upper, lower < upper
  double upper = kNever;
};

class Integrator final : public Block {
 public:
  explicit Integrator(const IntegratorSettings& settings);
  static BlockType Describe();

  void CalcOutput(int port, const Context& context, VectorRef output) const override;
  void CalcDerivatives(const Context& context, VectorRef derivatives) const override;
  void CalcZeroCrossings(const Context& context, VectorRef functions) const override;
  bool CalcStateReset(const Context& context, VectorRef state) const override;

 private:
  // Zero crossings: per element x - upper, x - lower and u when limited, then the trigger.
  bool limited() const;
  bool HeldAtUpper(const Context& context, int element) const;
  bool HeldAtLower(const Context& context, int element) const;

  IntegratorSettings settings_;
  Eigen::VectorXd x0_;
  ResetCrossing trigger_;
  int u_;
  int reset_ = -1;  // the trigger port, or -1
  int xr_ = -1;     // the reset value port, or -1
  int trigger_crossing_ = 0;
};

}  // namespace blocksim
