#pragma once
// The constants of a permanent magnet DC motor driving its load through a gearbox, shared by the
// physical form (PmdcMotor) and the Brunovsky form (PmdcMotorBrunovsky). The defaults are the
// paper's motor (Section 6, its ref. [46]); J and b are the equivalent values at the motor
// shaft (J = J_m + J_L / N^2, b = b_m + b_L / N^2).

#include <vector>

#include "core/parameters.h"

namespace blocksim {

class ParameterRules;

struct PmdcConstants {
  double R = 0.1557;   // armature resistance [Ohm]
  double L = 0.82;     // armature inductance [H]
  double Kb = 1.185;   // back-emf constant [V*s/rad]
  double Kt = 1.1882;  // torque constant [N*m/A]
  double J = 0.2752;   // equivalent inertia at the motor shaft [kg*m^2]
  double b = 0.3922;   // equivalent viscous damping at the motor shaft [N*m*s/rad]
  double N = 3;        // gear ratio: motor speed / load speed

  // The gain of the voltage v in y'' for the load speed y = w / N: Kt / (L J N), the b0 that an
  // extended state observer on y uses (1.75512 for the defaults).
  constexpr double InputGain() const { return Kt / (L * J * N); }

  // The parameter specs R, L, Kb, Kt, J, b, N and their reading and checking.
  static std::vector<ParameterSpec> Specs();
  static PmdcConstants FromParameters(const Parameters& parameters);
  // These constants; throws ParameterError for one out of its physical range.
  const PmdcConstants& Checked(const ParameterRules& rules) const;
};

}  // namespace blocksim
