#include "blocks/plants/pmdc_constants.h"

#include "blocks/parameter_rules.h"

namespace blocksim {

std::vector<ParameterSpec> PmdcConstants::Specs() {
  const PmdcConstants d;
  return {Number("R", d.R, "Ohm", "armature resistance"),
          Number("L", d.L, "H", "armature inductance"),
          Number("Kb", d.Kb, "V*s/rad", "back-emf constant"),
          Number("Kt", d.Kt, "N*m/A", "torque constant"),
          Number("J", d.J, "kg*m^2", "equivalent inertia at the motor shaft"),
          Number("b", d.b, "N*m*s/rad", "equivalent viscous damping at the motor shaft"),
          Number("N", d.N, "", "gear ratio: motor speed / load speed")};
}

PmdcConstants PmdcConstants::FromParameters(const Parameters& p) {
  return {p.GetNumber("R"), p.GetNumber("L"), p.GetNumber("Kb"), p.GetNumber("Kt"),
          p.GetNumber("J"), p.GetNumber("b"), p.GetNumber("N")};
}

const PmdcConstants& PmdcConstants::Checked(const ParameterRules& rules) const {
  rules.NonNegative("R", R);
  rules.Positive("L", L);
  rules.NonNegative("Kb", Kb);
  rules.Positive("Kt", Kt);
  rules.Positive("J", J);
  rules.NonNegative("b", b);
  rules.Positive("N", N);
  return *this;
}

}  // namespace blocksim
