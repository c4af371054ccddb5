#include "blocks/plants/pmdc_motor.h"

#include "blocks/parameter_rules.h"

namespace blocksim {
namespace {

constexpr ParameterRules kRules("PmdcMotor");

PmdcMotorSettings FromParameters(const Parameters& p) {
  return {PmdcConstants::FromParameters(p), p.GetNumber("Fc"), p.GetNumber("w0"), p.GetNumber("i0"),
          p.GetNumber("b0")};
}

}  // namespace

PmdcMotor::PmdcMotor(const PmdcMotorSettings& s)
    : Block("PmdcMotor"),
      c_(s.motor.Checked(kRules)),
      Fc_(kRules.NonNegative("Fc", s.Fc)),
      b0_(kRules.Finite("b0", s.b0) == 0 ? c_.InputGain() : s.b0) {
  DeclareInput("v", 1, "V");
  DeclareInput("T_ext", 1, "N*m");
  DeclareOutput("y", 1, "rad/s", Feedthrough::None());
  DeclareOutput("w", 1, "rad/s", Feedthrough::None());
  DeclareOutput("i", 1, "A", Feedthrough::None());
  DeclareOutput("dw", 1, "rad/s^2", Feedthrough::Of({kExternalTorque}));
  DeclareOutput("dy", 1, "rad/s^2", Feedthrough::Of({kExternalTorque}));
  DeclareOutput("x3", 1, "rad/s^2", Feedthrough::Of({kVoltage, kExternalTorque}));
  DeclareContinuousState(Eigen::Vector2d(kRules.Finite("w0", s.w0), kRules.Finite("i0", s.i0)),
                         {"w", "i"});
  // Without friction nothing switches, and a crossing would only cost located events.
  if (Fc_ > 0) DeclareZeroCrossings(1);
}

PmdcMotor::PmdcMotor(const Parameters& parameters)
    : PmdcMotor(FromParameters(BlockRegistry::Complete(Describe(), parameters))) {}

double PmdcMotor::LoadTorque(const Context& context) const {
  const double friction = Fc_ > 0 ? Fc_ * context.mode(0) : 0.0;
  return (context.input_value(kExternalTorque) + friction) / c_.N;
}

double PmdcMotor::MotorAcceleration(const Context& context) const {
  const auto x = context.continuous_state();
  return (c_.Kt * x[1] - LoadTorque(context) - c_.b * x[0]) / c_.J;
}

double PmdcMotor::CurrentRate(const Context& context) const {
  const auto x = context.continuous_state();
  return (-c_.R * x[1] + context.input_value(kVoltage) - c_.Kb * x[0]) / c_.L;
}

void PmdcMotor::CalcOutput(int port, const Context& context, VectorRef output) const {
  const auto x = context.continuous_state();
  switch (port) {
    case kLoadSpeed:
      output[0] = x[0] / c_.N;
      break;
    case kMotorSpeed:
      output[0] = x[0];
      break;
    case kCurrent:
      output[0] = x[1];
      break;
    case kMotorAcceleration:
      output[0] = MotorAcceleration(context);
      break;
    case kLoadAcceleration:
      output[0] = MotorAcceleration(context) / c_.N;
      break;
    case kDisturbance: {
      const double ddy =
          (c_.Kt * CurrentRate(context) - c_.b * MotorAcceleration(context)) / (c_.J * c_.N);
      output[0] = ddy - b0_ * context.input_value(kVoltage);
      break;
    }
  }
}

void PmdcMotor::CalcDerivatives(const Context& context, VectorRef derivatives) const {
  derivatives[0] = MotorAcceleration(context);
  derivatives[1] = CurrentRate(context);
}

void PmdcMotor::CalcZeroCrossings(const Context& context, VectorRef functions) const {
  if (Fc_ > 0) functions[0] = context.continuous_state()[0];
}

BlockType PmdcMotor::Describe() {
  const PmdcMotorSettings d;
  std::vector<ParameterSpec> specs = PmdcConstants::Specs();
  specs.push_back(Number("Fc", d.Fc, "N*m", "Coulomb friction torque at the load side"));
  specs.push_back(Number("w0", d.w0, "rad/s", "initial motor speed"));
  specs.push_back(Number("i0", d.i0, "A", "initial current"));
  specs.push_back(Number("b0", d.b0, "rad/s^2/V",
                         "input gain that output x3 is relative to; 0: Kt/(L J N) of this motor"));
  return {"PmdcMotor",
          "plants",
          "PMDC motor with gearbox, Coulomb friction and load torque (physical form)",
          "J w' = Kt i - T_L - b w,  L i' = -R i + v - Kb w   (38), (A.1)\n"
          "T_L = (T_ext + Fc sgn(w)) / N   (40), sgn(w) from the zero crossing g = w\n"
          "y = w / N,  dw = w',  dy = w' / N\n"
          "x3 = y'' - b0 v,  y'' = (Kt i' - b w') / (J N)  (T_L' = 0 between events)",
          std::move(specs),
          [](const Parameters& p) { return std::make_unique<PmdcMotor>(p); }};
}

}  // namespace blocksim
