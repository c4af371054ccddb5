#include "blocks/math/pid.h"

namespace blocksim {
namespace {

const ParameterTable<PidSettings>& Table() {
  static const ParameterTable<PidSettings> table("Pid", PidFields<PidSettings>());
  return table;
}

}  // namespace

Pid::Pid(const PidSettings& settings)
    : Block(Table().block_type()), law_(PidLaw::From(type(), Table().Check(settings))) {
  r_ = DeclareInput("r");
  y_ = DeclareInput("y");
  if (law_.tracking) track_ = DeclareInput("track");
  DeclareOutput("u", 1, "", Feedthrough::Of({r_, y_}));
  DeclareContinuousState(Eigen::Vector2d::Zero(), {"x_i", "x_f"});
  DeclareZeroCrossings(3);
}

BlockType Pid::Describe() {
  return DescribeBlock<Pid>(
      Table(), BlockCategory::kMath,
      "A PID controller: set-point weights, filtered derivative, limits, anti-windup, tracking.",
      "v = Kp (b r - y) + x_i + Kd N (c r - y - x_f),  x_f' = N (c r - y - x_f)\n"
      "x_i' = Ki (r - y) [+ Kb (u - v)] [+ Kt (track - u)], 0 while clamping\n"
      "u = clip(v, lower, upper); parallel: Kp, Ki, Kd = P, I, D; ideal: P, P I, P D",
      {{"P", 2.0}, {"I", 2.0}});
}

double Pid::Unlimited(const Context& context) const {
  const double r = context.input_value(r_), y = context.input_value(y_);
  const auto x = context.continuous_state();
  return law_.kp * (law_.b * r - y) + x[0] + law_.kd * law_.n * (law_.c * r - y - x[1]);
}

double Pid::Limited(const Context& context, double v) const {
  return context.mode(0) > 0 ? law_.upper : (context.mode(1) < 0 ? law_.lower : v);
}

void Pid::CalcOutput(int, const Context& context, VectorRef output) const {
  output[0] = Limited(context, Unlimited(context));
}

void Pid::CalcDerivatives(const Context& context, VectorRef derivatives) const {
  const double r = context.input_value(r_), y = context.input_value(y_);
  const double v = Unlimited(context), u = Limited(context, v);
  derivatives[1] = law_.n * (law_.c * r - y - context.continuous_state()[1]);
  // Clamping from the modes of the limits and of Ki e, held over the step.
  const double side = context.mode(0) > 0 ? 1 : (context.mode(1) < 0 ? -1 : 0);
  if (law_.Clamps(side, context.mode(2))) {
    derivatives[0] = 0;
    return;
  }
  const double track = track_ < 0 ? 0 : context.input_value(track_);
  derivatives[0] = law_.ki * (r - y) + law_.Correction(v, u, track);
}

void Pid::CalcZeroCrossings(const Context& context, VectorRef functions) const {
  const double v = Unlimited(context);
  functions[0] = v - law_.upper;
  functions[1] = v - law_.lower;
  functions[2] = law_.ki * (context.input_value(r_) - context.input_value(y_));
}

}  // namespace blocksim
