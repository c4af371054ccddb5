#include "blocks/math/pid.h"

#include "blocks/nonlinear/band.h"

namespace blocksim {
namespace {

const ParameterTable<PidSettings>& Table() {
  static const ParameterTable<PidSettings> table("Pid", [] {
    auto fields = PidFields<PidSettings>();
    fields.push_back(Field("reset", &PidSettings::reset, "",
                           "restart the integral when input reset crosses zero in this direction")
                         .Rule(ResetCrossing::Directions())
                         .Structural());
    return fields;
  }());
  return table;
}

// The zero crossings: v - upper, v - lower, Ki e, then the reset trigger.
constexpr int kTriggerCrossing = 3;

}  // namespace

Pid::Pid(const PidSettings& settings)
    : Block(Table().block_type()),
      law_(PidLaw::From(type(), Table().Check(settings))),
      trigger_(settings.reset) {
  r_ = DeclareInput("r");
  y_ = DeclareInput("y");
  if (law_.tracking) track_ = DeclareInput("track");
  if (trigger_.enabled()) reset_ = DeclareInput("reset");
  DeclareOutput("u", 1, "", Feedthrough::Of({r_, y_}));
  DeclareContinuousState(Eigen::Vector2d::Zero(), {"x_i", "x_f"});
  DeclareZeroCrossings(kTriggerCrossing + (reset_ >= 0 ? 1 : 0));
  if (reset_ >= 0) DeclareStateReset();
}

BlockType Pid::Describe() {
  return DescribeBlock<Pid>(
      Table(), BlockCategory::kMath,
      "A PID controller: set-point weights, filtered derivative, limits, anti-windup, tracking.",
      "v = Kp (b r - y) + x_i + Kd N (c r - y - x_f),  x_f' = N (c r - y - x_f)\n"
      "x_i' = Ki (r - y) [+ Kb (u - v)] [+ Kt (track - u)], 0 while clamping\n"
      "u = clip(v, lower, upper); parallel: Kp, Ki, Kd = P, I, D; ideal: P, P I, P D\n"
      "x_i = 0, x_f = c r - y when reset crosses zero",
      {{"P", 2.0}, {"I", 2.0}});
}

double Pid::Unlimited(const Context& context) const {
  const double r = context.input_value(r_), y = context.input_value(y_);
  const auto x = context.continuous_state();
  return law_.kp * (law_.b * r - y) + x[0] + law_.kd * law_.n * (law_.c * r - y - x[1]);
}

double Pid::Limited(const Context& context, double v) const {
  const int side = BandSide(context, 0);
  return side > 0 ? law_.upper : (side < 0 ? law_.lower : v);
}

void Pid::CalcOutput(int, const Context& context, VectorRef output) const {
  output[0] = Limited(context, Unlimited(context));
}

void Pid::CalcDerivatives(const Context& context, VectorRef derivatives) const {
  const double r = context.input_value(r_), y = context.input_value(y_);
  const double v = Unlimited(context), u = Limited(context, v);
  derivatives[1] = law_.n * (law_.c * r - y - context.continuous_state()[1]);
  // Clamping from the modes of the limits and of Ki e, held over the step.
  if (law_.Clamps(BandSide(context, 0), context.mode(2))) {
    derivatives[0] = 0;
    return;
  }
  const double track = track_ < 0 ? 0 : context.input_value(track_);
  derivatives[0] = law_.ki * (r - y) + law_.Correction(v, u, track);
}

void Pid::CalcZeroCrossings(const Context& context, VectorRef functions) const {
  const double v = Unlimited(context);
  CalcBandCrossings(ConstVectorRef(&v, 1), law_.lower, law_.upper, functions);
  functions[2] = law_.ki * (context.input_value(r_) - context.input_value(y_));
  if (reset_ >= 0) functions[kTriggerCrossing] = context.input_value(reset_);
}

bool Pid::CalcStateReset(const Context& context, VectorRef state) const {
  if (!trigger_.Fired(context, kTriggerCrossing)) return false;
  state[0] = 0;
  state[1] = law_.c * context.input_value(r_) - context.input_value(y_);
  return true;
}

}  // namespace blocksim
