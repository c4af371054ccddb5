#include "blocks/plants/pmdc_motor.h"

#include <algorithm>
#include <cmath>

#include "core/sgn.h"

namespace blocksim {
namespace {

const ParameterTable<PmdcMotorSettings>& Table() {
  using S = PmdcMotorSettings;
  static const ParameterTable<S> table("PmdcMotor", [] {
    auto fields = PmdcConstantFields<S>();
    fields.push_back(Field("Fc", &S::Fc, "N*m", "Coulomb friction torque at the load side")
                         .Rule(NonNegative())
                         .Required());
    fields.push_back(Field("w0", &S::w0, "rad/s", "initial motor speed"));
    fields.push_back(Field("i0", &S::i0, "A", "initial current"));
    fields.push_back(Field("b0", &S::b0, "rad/s^2/V",
                           "input gain that output x3 is relative to (the observer's b0)")
                         .Required());
    return fields;
  }());
  return table;
}

}  // namespace

PmdcMotor::PmdcMotor(const PmdcMotorSettings& settings)
    : Block(Table().block_type()),
      settings_(Table().Check(settings)),
      voltage_(DeclareInput("v", 1, "V")),
      external_torque_(DeclareInput("T_ext", 1, "N*m")),
      load_speed_(DeclareOutput("y", 1, "rad/s", Feedthrough::None())),
      motor_speed_(DeclareOutput("w", 1, "rad/s", Feedthrough::None())),
      current_(DeclareOutput("i", 1, "A", Feedthrough::None())),
      motor_acceleration_(DeclareOutput("dw", 1, "rad/s^2", Feedthrough::Of({external_torque_}))),
      load_acceleration_(DeclareOutput("dy", 1, "rad/s^2", Feedthrough::Of({external_torque_}))) {
  DeclareOutput("x3", 1, "rad/s^2", Feedthrough::Of({voltage_, external_torque_}));
  DeclareContinuousState(Eigen::Vector2d(settings_.w0, settings_.i0), {"w", "i"});
  // Without friction nothing switches, and a crossing would only cost located events.
  if (settings_.Fc > 0) DeclareZeroCrossings(kCrossings);
}

double PmdcMotor::HoldingFriction(const Context& context) const {
  const PmdcMotorSettings& c = settings_;
  const auto x = context.continuous_state();
  return c.N * (c.Kt * x[1] - c.b * x[0]) - context.input_value(external_torque_);
}

bool PmdcMotor::Stuck(const Context& context) const {
  return settings_.Fc > 0 && context.mode(kSpeed) == 0 && context.mode(kHoldMargin) >= 0;
}

double PmdcMotor::MotorAcceleration(const Context& context) const {
  const PmdcMotorSettings& c = settings_;
  const auto x = context.continuous_state();
  const double external = context.input_value(external_torque_);
  if (!(c.Fc > 0)) return (c.Kt * x[1] - external / c.N - c.b * x[0]) / c.J;
  if (context.mode(kSpeed) != 0) {
    // Moving: the friction opposes the motion.
    return (c.Kt * x[1] - (external + c.Fc * context.mode(kSpeed)) / c.N - c.b * x[0]) / c.J;
  }
  // At w = 0, J w' = (H - F) / N with H the holding torque and F the friction. Stuck, F = H
  // exactly, so w' is 0, not a rounding residue that would move w off zero and read as a
  // crossing. Breaking away, F = Fc sgn(H): w' has the sign of H, never the other one by
  // rounding when |H| has only just passed Fc.
  if (Stuck(context)) return 0.0;
  const double holding = HoldingFriction(context);
  return Sgn(holding) * std::max(0.0, std::abs(holding) - c.Fc) / (c.N * c.J);
}

double PmdcMotor::CurrentRate(const Context& context) const {
  const PmdcMotorSettings& c = settings_;
  const auto x = context.continuous_state();
  return (-c.R * x[1] + context.input_value(voltage_) - c.Kb * x[0]) / c.L;
}

void PmdcMotor::CalcOutput(int port, const Context& context, VectorRef output) const {
  const PmdcMotorSettings& c = settings_;
  const auto x = context.continuous_state();
  if (port == load_speed_) {
    output[0] = x[0] / c.N;
  } else if (port == motor_speed_) {
    output[0] = x[0];
  } else if (port == current_) {
    output[0] = x[1];
  } else if (port == motor_acceleration_) {
    output[0] = MotorAcceleration(context);
  } else if (port == load_acceleration_) {
    output[0] = MotorAcceleration(context) / c.N;
  } else {  // x3
    // While static friction holds the motor, w' = 0 at all times, so y'' = 0 as well.
    const double ddy =
        Stuck(context)
            ? 0.0
            : (c.Kt * CurrentRate(context) - c.b * MotorAcceleration(context)) / (c.J * c.N);
    output[0] = ddy - c.b0 * context.input_value(voltage_);
  }
}

void PmdcMotor::CalcDerivatives(const Context& context, VectorRef derivatives) const {
  derivatives[0] = MotorAcceleration(context);
  derivatives[1] = CurrentRate(context);
}

void PmdcMotor::CalcZeroCrossings(const Context& context, VectorRef functions) const {
  if (!(settings_.Fc > 0)) return;
  functions[kSpeed] = context.continuous_state()[0];
  // The margin matters only while the motor is at w = 0; moving, it stays on its positive side,
  // so that the torque swinging past Fc in motion costs no located events.
  functions[kHoldMargin] =
      context.mode(kSpeed) == 0 ? settings_.Fc - std::abs(HoldingFriction(context)) : settings_.Fc;
}

BlockType PmdcMotor::Describe() {
  Parameters example = PaperMotorParameters();
  example.Set("Fc", 1.0);
  example.Set("b0", 1.75512);
  return DescribeBlock<PmdcMotor>(
      Table(), BlockCategory::kPlants,
      "PMDC motor with gearbox, Coulomb friction and load torque (physical form)",
      "J w' = Kt i - T_L - b w,  L i' = -R i + v - Kb w   (38), (A.1)\n"
      "T_L = (T_ext + Fc sgn(w)) / N   (40), sgn(w) from the zero crossing g1 = w;\n"
      "  at w = 0, Fc sgn(w) is the torque in [-Fc, Fc] that keeps w' = 0 (stuck) until\n"
      "  g2 = Fc - |N (Kt i - b w) - T_ext| crosses zero (breakaway)\n"
      "y = w / N,  dw = w',  dy = w' / N\n"
      "x3 = y'' - b0 v,  y'' = (Kt i' - b w') / (J N)  (T_L' = 0 between events)",
      std::move(example));
}

}  // namespace blocksim
