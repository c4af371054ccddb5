#pragma once
// PmdcMotor: permanent magnet DC motor with gearbox, Coulomb friction and an external load
// torque, in its physical form (the paper's eqs. (38), (A.1) and (40)):
//
//   J w' = Kt i - T_L - b w
//   L i' = -R i + v - Kb w
//   T_L  = (T_ext + Fc sgn(w)) / N
//   y    = w / N
//
// w is the motor-side speed, y the load speed after the gearbox; T_ext and Fc act at the load
// side and reach the motor divided by N.
//
// Friction. sgn(w) switches where the speed crosses zero, so it is a zero crossing, g1 = w, and
// the friction term uses the crossing's mode (held over a major step) rather than the live sign
// of w: the solver integrates a smooth right-hand side and the switch happens exactly at the
// located crossing. With that mode at 0 (w exactly 0 and staying there, or sliding along w = 0:
// see docs/engine.md) the motor sticks: sgn(w) at w = 0 is the set [-1, 1] (Filippov's reading
// of a discontinuous right-hand side, and what fixed-step runs converge to as the step shrinks),
// so the friction is the torque in [-Fc, Fc] that keeps w' = 0 exactly. It holds while the
// torque it must cancel, N (Kt i - b w) - T_ext, is at most Fc: a second zero crossing,
// g2 = Fc - |N (Kt i - b w) - T_ext| (held at Fc while the motor moves), locates the breakaway,
// after which the friction is Fc against the breaking torque until w leaves zero. A friction of
// 0 at w = 0 would let the motor run free for every step it sticks, and adaptive runs would
// drift from fixed-step ones. With Fc = 0 the block declares no crossing.
//
// Generalized disturbance. For a second-order ESO on y with input gain b0, the plant is
// y'' = x3 + b0 v, and x3 is everything in y'' except b0 v (the paper's x3 = L(t), Section 3).
// The block gives it from its own equations,
//
//   x3 = y'' - b0 v,   y'' = w'' / N,   w'' = (Kt i' - b w' - T_L') / J,
//
// taking T_L' = 0: between events T_ext is piecewise constant and the friction mode is held (at
// a step of T_ext or a friction switch, T_L' is an impulse and x3 is undefined). b0 is required:
// it is the observer's, not the motor's (with b0 = Kt / (L J N) of this motor, x3 holds no v),
// and a diagram whose observer keeps a nominal b0 while the plant's constants change (the
// paper's Fig. 6) gives the observer's value, so that x3 is the disturbance that observer
// estimates.
//
// Ports: inputs v [V] (armature voltage) and T_ext [N*m] (load torque, load side); outputs
// y [rad/s] (load speed), w [rad/s] (motor speed), i [A] (current), all from the state only;
// dw [rad/s^2] (w') and dy [rad/s^2] (y' = w' / N), which read T_ext; x3 [rad/s^2], which reads
// v and T_ext.

#include <limits>

#include "blocks/plants/pmdc_constants.h"
#include "core/block.h"
#include "core/block_type.h"

namespace blocksim {

// The NaNs are placeholders for required values.
struct PmdcMotorSettings : PmdcConstants {
  double Fc = std::numeric_limits<double>::quiet_NaN();  // Coulomb friction at the load [N*m]
  double w0 = 0;                                         // initial motor speed [rad/s]
  double i0 = 0;                                         // initial current [A]
  double b0 = std::numeric_limits<double>::quiet_NaN();  // input gain x3 is relative to
};

class PmdcMotor final : public Block {
 public:
  explicit PmdcMotor(const PmdcMotorSettings& settings);
  static BlockType Describe();

  double b0() const { return settings_.b0; }

  void CalcOutput(int port, const Context& context, VectorRef output) const override;
  void CalcDerivatives(const Context& context, VectorRef derivatives) const override;
  void CalcZeroCrossings(const Context& context, VectorRef functions) const override;

 private:
  // The load-side friction torque that would hold the motor still: N (Kt i - b w) - T_ext.
  double HoldingFriction(const Context& context) const;
  // Whether w's mode is 0 and static friction holds the motor (the margin's mode not negative).
  bool Stuck(const Context& context) const;
  double MotorAcceleration(const Context& context) const;
  // i' = (-R i + v - Kb w) / L.
  double CurrentRate(const Context& context) const;

  // The zero crossings: g1 = w and g2, the margin of static friction at w = 0.
  static constexpr int kSpeed = 0;
  static constexpr int kHoldMargin = 1;
  static constexpr int kCrossings = 2;

  PmdcMotorSettings settings_;
  int voltage_;
  int external_torque_;
  int load_speed_;
  int motor_speed_;
  int current_;
  int motor_acceleration_;
  int load_acceleration_;
};

}  // namespace blocksim
