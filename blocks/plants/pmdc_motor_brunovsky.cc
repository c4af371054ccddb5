#include "blocks/plants/pmdc_motor_brunovsky.h"

#include "blocks/parameter_rules.h"

namespace blocksim {
namespace {

constexpr ParameterRules kRules("PmdcMotorBrunovsky");

PmdcMotorBrunovskySettings FromParameters(const Parameters& p) {
  return {PmdcConstants::FromParameters(p), p.GetNumber("w0"), p.GetNumber("dw0")};
}

}  // namespace

PmdcMotorBrunovsky::PmdcMotorBrunovsky(const PmdcMotorBrunovskySettings& s)
    : Block("PmdcMotorBrunovsky") {
  const PmdcConstants& c = s.motor.Checked(kRules);
  N_ = c.N;
  a1_ = (c.R * c.b + c.Kt * c.Kb) / (c.L * c.J);
  a2_ = (c.L * c.b + c.R * c.J) / (c.L * c.J);
  g_ = c.Kt / (c.L * c.J);
  DeclareInput("v", 1, "V");
  DeclareInput("d", 1, "V");
  DeclareOutput("y", 1, "rad/s", Feedthrough::None());
  DeclareOutput("w", 1, "rad/s", Feedthrough::None());
  DeclareOutput("dw", 1, "rad/s^2", Feedthrough::None());
  DeclareContinuousState(Eigen::Vector2d(kRules.Finite("w0", s.w0), kRules.Finite("dw0", s.dw0)),
                         {"x1", "x2"});
}

PmdcMotorBrunovsky::PmdcMotorBrunovsky(const Parameters& parameters)
    : PmdcMotorBrunovsky(FromParameters(BlockRegistry::Complete(Describe(), parameters))) {}

void PmdcMotorBrunovsky::CalcOutput(int port, const Context& context, VectorRef output) const {
  const auto x = context.continuous_state();
  output[0] = port == kLoadSpeed ? x[0] / N_ : port == kMotorSpeed ? x[0] : x[1];
}

void PmdcMotorBrunovsky::CalcDerivatives(const Context& context, VectorRef derivatives) const {
  const auto x = context.continuous_state();
  derivatives[0] = x[1];
  derivatives[1] = -a1_ * x[0] - a2_ * x[1] +
                   g_ * (context.input_value(kVoltage) + context.input_value(kDisturbance));
}

BlockType PmdcMotorBrunovsky::Describe() {
  const PmdcMotorBrunovskySettings d;
  std::vector<ParameterSpec> specs = PmdcConstants::Specs();
  specs.push_back(Number("w0", d.w0, "rad/s", "initial motor speed x1"));
  specs.push_back(Number("dw0", d.dw0, "rad/s^2", "initial motor acceleration x2"));
  return {"PmdcMotorBrunovsky",
          "plants",
          "PMDC motor in Brunovsky form, driven by v and an equivalent input disturbance d",
          "x1' = x2   (39), (A.6)\n"
          "x2' = -(R b + Kt Kb)/(L J) x1 - (L b + R J)/(L J) x2 + Kt/(L J) (v + d)\n"
          "y = x1 / N,  d = -(R/Kt) T_L - (L/Kt) T_L'",
          std::move(specs),
          [](const Parameters& p) { return std::make_unique<PmdcMotorBrunovsky>(p); }};
}

}  // namespace blocksim
