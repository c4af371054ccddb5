#pragma once
// Pid: a continuous PID controller with set-point weights, a filtered derivative, output limits
// with anti-windup and a tracking input (the law and its parameters: pid_settings.h). With
// the parallel gains Kp = P, Ki, Kd (ideal form: Ki = P I, Kd = P D):
//
//   v  = Kp (b r - y) + x_i + Kd N (e_d - x_f),   e_d = c r - y
//   x_f' = N (e_d - x_f)                            (so Kd N (e_d - x_f) = Kd N s / (s + N) e_d)
//   x_i' = Ki (r - y) + Kb (u - v) [back-calculation] + Kt (track - u) [tracking on]
//   x_i' = 0 while clamping holds the integral (the limit active, Ki e pushing into it)
//   u  = min(max(v, lower), upper)
//
// from x_i = x_f = 0. Zero crossings v - upper, v - lower and Ki e choose the limited branch
// and the clamping from their modes (as Saturation does), so an adaptive solver steps onto the
// switches.
//
// Reset (reset = rising, falling or either): when the input reset crosses zero in that
// direction, the engine's reset map jumps the state as Integrator's reset does (the same trigger,
// blocks/math/reset_crossing.h, located as a zero crossing):
//
//   x_i = 0,   x_f = c r - y      (so neither the integral nor the derivative kicks)
//
// A PI's u thus jumps by minus the integral it had: -Ki e t_r for a constant error e from 0 on,
// reset at t_r.
//
// Ports: inputs r (reference), y (measurement), with tracking on track, with a reset reset
// -> output u (feedthrough from r and y; track and reset do not feed through).

#include "blocks/math/pid_settings.h"
#include "blocks/math/reset_crossing.h"
#include "core/block.h"
#include "core/block_type.h"

namespace blocksim {

class Pid final : public Block {
 public:
  explicit Pid(const PidSettings& settings);
  static BlockType Describe();

  void CalcOutput(int port, const Context& context, VectorRef output) const override;
  void CalcDerivatives(const Context& context, VectorRef derivatives) const override;
  void CalcZeroCrossings(const Context& context, VectorRef functions) const override;
  bool CalcStateReset(const Context& context, VectorRef state) const override;

 private:
  // v, the output before the limits.
  double Unlimited(const Context& context) const;
  // u from v and the modes of the limits.
  double Limited(const Context& context, double v) const;

  PidLaw law_;
  ResetCrossing trigger_;
  int r_;
  int y_;
  int track_ = -1;
  int reset_ = -1;
};

}  // namespace blocksim
