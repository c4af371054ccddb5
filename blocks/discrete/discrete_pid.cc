#include "blocks/discrete/discrete_pid.h"

namespace blocksim {
namespace {

const ParameterTable<DiscretePidSettings>& Table() {
  using S = DiscretePidSettings;
  static const ParameterTable<S> table("DiscretePid", [] {
    auto fields = PidFields<S>();
    fields.push_back(
        Field("method", &S::method, "",
              "the rule of the integral and the filter: forward, backward, trapezoidal")
            .Rule(IntegrationMethods()));
    fields.push_back(
        Field<S>("reset", &PidSettings::reset, "",
                 "when the reset input restarts the integral: none (no input), rising, "
                 "level")
            .Rule(ResetTriggers())
            .Structural());
    return WithSampleTime(std::move(fields));
  }());
  return table;
}

// The discrete state: what the next hit needs of this one, and the held output.
enum Slot {
  kIntegral,
  kFilter,
  kError,
  kDerivativeError,
  kUnlimited,
  kOutput,
  kResetSignal,
  kSlots
};

}  // namespace

DiscretePid::DiscretePid(const DiscretePidSettings& settings)
    : Block(Table().block_type()),
      law_(PidLaw::From(type(), Table().Check(settings))),
      rule_(ToIntegrationRule(settings.method)),
      period_(settings.period),
      reset_(ToResetTrigger(settings.reset)) {
  r_ = DeclareInput("r");
  y_ = DeclareInput("y");
  if (law_.tracking) track_ = DeclareInput("track");
  if (reset_ != ResetTrigger::kNone) reset_input_ = DeclareInput("reset");
  DeclareOutput("u", 1, "", Feedthrough::None());
  DeclareDiscreteState(Eigen::VectorXd::Zero(kSlots), settings.sample_time(),
                       {"x_i", "x_f", "e", "e_d", "v", "u", "reset"});
}

BlockType DiscretePid::Describe() {
  return DescribeBlock<DiscretePid>(
      Table(), BlockCategory::kDiscrete,
      "A sampled PID controller: the Pid's law with a forward, backward or trapezoidal rule "
      "and a reset input.",
      "x_i[k] = x_i[k-1] + T Ki (now e[k] + previous e[k-1]) [+ T Kb (u - v)[k-1]]"
      " [+ T Kt (track[k] - u[k-1])]\n"
      "x_f[k] (1 + T N now) = x_f[k-1] + T N (now e_d[k] + previous (e_d - x_f)[k-1])\n"
      "v[k] = Kp (b r - y) + x_i[k] + Kd N (e_d[k] - x_f[k]),  u[k] = clip(v[k], lower, upper)",
      {{"P", 2.0}, {"I", 2.0}, {"period", 1e-3}});
}

void DiscretePid::CalcOutput(int, const Context& context, VectorRef output) const {
  output[0] = context.discrete_state()[kOutput];
}

void DiscretePid::CalcDiscreteUpdate(const Context& context, VectorRef next) const {
  const auto s = context.discrete_state();
  const double r = context.input_value(r_), y = context.input_value(y_);
  const double e = r - y, e_d = law_.c * r - y;
  const double reset = reset_input_ < 0 ? 0 : context.input_value(reset_input_);
  if (ResetFires(reset_, s[kResetSignal], reset)) {
    next[kIntegral] = 0;
    next[kFilter] = e_d;
  } else {
    const double side = s[kUnlimited] > s[kOutput] ? 1 : (s[kUnlimited] < s[kOutput] ? -1 : 0);
    const double integrand = law_.ki * (rule_.now * e + rule_.previous * s[kError]);
    const double integral_step = law_.Clamps(side, integrand) ? 0 : period_ * integrand;
    const double track = track_ < 0 ? 0 : context.input_value(track_);
    next[kIntegral] =
        s[kIntegral] + integral_step + period_ * law_.Correction(s[kUnlimited], s[kOutput], track);
    const double tn = period_ * law_.n;
    next[kFilter] = (s[kFilter] +
                     tn * (rule_.now * e_d + rule_.previous * (s[kDerivativeError] - s[kFilter]))) /
                    (1 + tn * rule_.now);
  }
  const double v =
      law_.kp * (law_.b * r - y) + next[kIntegral] + law_.kd * law_.n * (e_d - next[kFilter]);
  next[kError] = e;
  next[kDerivativeError] = e_d;
  next[kUnlimited] = v;
  next[kOutput] = law_.Limit(v);
  next[kResetSignal] = reset;
}

}  // namespace blocksim
