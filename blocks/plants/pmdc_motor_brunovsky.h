#pragma once
// PmdcMotorBrunovsky: the PMDC motor of PmdcMotor in Brunovsky (integrator chain) form, the
// paper's eq. (39), derived in Appendix A (A.2)-(A.6):
//
//   x1' = x2
//   x2' = -(R b + Kt Kb) / (L J) x1 - (L b + R J) / (L J) x2 + Kt / (L J) (v + d)
//   y   = x1 / N
//
// with x1 = w (motor speed) and x2 = w' (motor acceleration). The load torque enters as the
// equivalent input disturbance d = -(R / Kt) T_L - (L / Kt) T_L', T_L = (T_ext + Fc sgn(w)) / N,
// which the diagram supplies. For smooth T_L the two forms give the same speed; for a step in
// T_L, d holds an impulse (w' jumps by -dT_L / J), which is why steps are simulated with the
// physical form.
//
// Ports: inputs v [V] and d [V] (equivalent input disturbance); outputs y [rad/s] (load speed),
// w [rad/s] (x1) and dw [rad/s^2] (x2), all from the state only.

#include "blocks/plants/pmdc_constants.h"
#include "core/block.h"
#include "core/block_type.h"

namespace blocksim {

struct PmdcMotorBrunovskySettings : PmdcConstants {
  double w0 = 0;   // initial x1 = w [rad/s]
  double dw0 = 0;  // initial x2 = w' [rad/s^2]
};

class PmdcMotorBrunovsky final : public Block {
 public:
  explicit PmdcMotorBrunovsky(const PmdcMotorBrunovskySettings& settings);
  static BlockType Describe();

  void CalcOutput(int port, const Context& context, VectorRef output) const override;
  void CalcDerivatives(const Context& context, VectorRef derivatives) const override;

 private:
  double N_;
  double a1_;  // coefficient of x1: (R b + Kt Kb) / (L J)
  double a2_;  // coefficient of x2: (L b + R J) / (L J)
  double g_;   // input gain Kt / (L J)
  int voltage_;
  int disturbance_;
  int load_speed_;
  int motor_speed_;
};

}  // namespace blocksim
