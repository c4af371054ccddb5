#include "blocks/plants/pmdc_motor_brunovsky.h"

namespace blocksim {
namespace {

const ParameterTable<PmdcMotorBrunovskySettings>& Table() {
  using S = PmdcMotorBrunovskySettings;
  static const ParameterTable<S> table("PmdcMotorBrunovsky", [] {
    auto fields = PmdcConstantFields<S>();
    fields.push_back(Field("w0", &S::w0, "rad/s", "initial motor speed x1"));
    fields.push_back(Field("dw0", &S::dw0, "rad/s^2", "initial motor acceleration x2"));
    return fields;
  }());
  return table;
}

}  // namespace

PmdcMotorBrunovsky::PmdcMotorBrunovsky(const PmdcMotorBrunovskySettings& settings)
    : Block(Table().block_type()) {
  const PmdcMotorBrunovskySettings& c = Table().Check(settings);
  N_ = c.N;
  a1_ = (c.R * c.b + c.Kt * c.Kb) / (c.L * c.J);
  a2_ = (c.L * c.b + c.R * c.J) / (c.L * c.J);
  g_ = c.Kt / (c.L * c.J);
  voltage_ = DeclareInput("v", 1, "V");
  disturbance_ = DeclareInput("d", 1, "V");
  load_speed_ = DeclareOutput("y", 1, "rad/s", Feedthrough::None());
  motor_speed_ = DeclareOutput("w", 1, "rad/s", Feedthrough::None());
  DeclareOutput("dw", 1, "rad/s^2", Feedthrough::None());
  DeclareContinuousState(Eigen::Vector2d(c.w0, c.dw0), {"x1", "x2"});
}

void PmdcMotorBrunovsky::CalcOutput(int port, const Context& context, VectorRef output) const {
  const auto x = context.continuous_state();
  output[0] = port == load_speed_ ? x[0] / N_ : port == motor_speed_ ? x[0] : x[1];
}

void PmdcMotorBrunovsky::CalcDerivatives(const Context& context, VectorRef derivatives) const {
  const auto x = context.continuous_state();
  derivatives[0] = x[1];
  derivatives[1] = -a1_ * x[0] - a2_ * x[1] +
                   g_ * (context.input_value(voltage_) + context.input_value(disturbance_));
}

BlockType PmdcMotorBrunovsky::Describe() {
  return DescribeBlock<PmdcMotorBrunovsky>(
      Table(), BlockCategory::kPlants,
      "PMDC motor in Brunovsky form, driven by v and an equivalent input disturbance d",
      "x1' = x2   (39), (A.6)\n"
      "x2' = -(R b + Kt Kb)/(L J) x1 - (L b + R J)/(L J) x2 + Kt/(L J) (v + d)\n"
      "y = x1 / N,  d = -(R/Kt) T_L - (L/Kt) T_L'",
      PaperMotorParameters());
}

}  // namespace blocksim
