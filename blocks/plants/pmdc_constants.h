#pragma once
// The constants of a permanent magnet DC motor driving its load through a gearbox, shared by the
// physical form (PmdcMotor) and the Brunovsky form (PmdcMotorBrunovsky). J and b are the
// equivalent values at the motor shaft (J = J_m + J_L / N^2, b = b_m + b_L / N^2). A motor has
// no neutral constants, so each is required; the paper's motor (Section 6, its ref. [46]) is set
// in models/pmdc_drive.xml.

#include <limits>
#include <vector>

#include "core/parameter_table.h"
#include "core/parameters.h"

namespace blocksim {

// The NaNs are placeholders for required values.
struct PmdcConstants {
  double R = std::numeric_limits<double>::quiet_NaN();   // armature resistance [Ohm]
  double L = std::numeric_limits<double>::quiet_NaN();   // armature inductance [H]
  double Kb = std::numeric_limits<double>::quiet_NaN();  // back-emf constant [V*s/rad]
  double Kt = std::numeric_limits<double>::quiet_NaN();  // torque constant [N*m/A]
  double J = std::numeric_limits<double>::quiet_NaN();   // equivalent inertia [kg*m^2]
  double b = std::numeric_limits<double>::quiet_NaN();   // equivalent viscous damping [N*m*s/rad]
  double N = std::numeric_limits<double>::quiet_NaN();   // gear ratio: motor speed / load speed

  // The gain of the voltage v in y'' for the load speed y = w / N: Kt / (L J N), the b0 that an
  // extended state observer on y uses (1.75512 for the paper's motor).
  constexpr double InputGain() const { return Kt / (L * J * N); }
};

// The fields R, L, Kb, Kt, J, b, N that the table of a motor whose settings derive from
// PmdcConstants starts with.
template <class Settings>
std::vector<ParameterField<Settings>> PmdcConstantFields() {
  return {Field<Settings>("R", &PmdcConstants::R, "Ohm", "armature resistance")
              .Rule(NonNegative())
              .Required(),
          Field<Settings>("L", &PmdcConstants::L, "H", "armature inductance")
              .Rule(Positive())
              .Required(),
          Field<Settings>("Kb", &PmdcConstants::Kb, "V*s/rad", "back-emf constant")
              .Rule(NonNegative())
              .Required(),
          Field<Settings>("Kt", &PmdcConstants::Kt, "N*m/A", "torque constant")
              .Rule(Positive())
              .Required(),
          Field<Settings>("J", &PmdcConstants::J, "kg*m^2", "equivalent inertia at the motor shaft")
              .Rule(Positive())
              .Required(),
          Field<Settings>("b", &PmdcConstants::b, "N*m*s/rad",
                          "equivalent viscous damping at the motor shaft")
              .Rule(NonNegative())
              .Required(),
          Field<Settings>("N", &PmdcConstants::N, "", "gear ratio: motor speed / load speed")
              .Rule(Positive())
              .Required()};
}

// The paper's motor as the parameters R .. N: the example of both motor blocks.
Parameters PaperMotorParameters();

}  // namespace blocksim
