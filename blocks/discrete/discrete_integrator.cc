#include "blocks/discrete/discrete_integrator.h"

#include "blocks/parameter_checks.h"
#include "core/base/numbers.h"

namespace blocksim {
namespace {

const ParameterTable<DiscreteIntegratorSettings>& Table() {
  using S = DiscreteIntegratorSettings;
  static const ParameterTable<S> table(
      "DiscreteIntegrator",
      WithSampleTime<S>(
          {Field("method", &S::method, "", "the integration rule: forward, backward, trapezoidal")
               .Rule(IntegrationMethods()),
           Field("gain", &S::gain, "", "K, the factor of the input"),
           Field("x0", &S::x0, "", "the initial and reset output: one value, or n"),
           Field("lower", &S::lower, "", "the lower limit of y; -inf for none").Rule(NotNan()),
           Field("upper", &S::upper, "", "the upper limit of y; inf for none").Rule(NotNan()),
           Field("reset", &S::reset, "",
                 "when the reset input sets y to x0: none (no input), rising, level")
               .Rule(ResetTriggers())
               .Structural(),
           Field("width", &S::width, "", "the width of u and y").Rule(PortWidth())}));
  return table;
}

}  // namespace

DiscreteIntegrator::DiscreteIntegrator(const DiscreteIntegratorSettings& settings)
    : Block(Table().block_type()),
      rule_(ToIntegrationRule(Table().Check(settings).method)),
      step_gain_(settings.gain * settings.period),
      lower_(settings.lower),
      upper_(settings.upper),
      reset_(ToResetTrigger(settings.reset)),
      width_(settings.width) {
  if (!(lower_ <= upper_)) {
    FailParameter(
        type(), "upper",
        "must not be below lower (" + FormatNumber(lower_) + "), got " + FormatNumber(upper_));
  }
  x0_ = BroadcastInitial(type(), CheckNonEmpty(type(), ToEigen(settings.x0), "x0"), width_, "x0");
  if ((x0_.array() < lower_).any() || (x0_.array() > upper_).any()) {
    FailParameter(type(), "x0", "must lie within [lower, upper]");
  }
  u_ = DeclareInput("u", width_);
  if (reset_ != ResetTrigger::kNone) reset_input_ = DeclareInput("reset");
  DeclareOutput("y", width_, "", Feedthrough::None());
  // (y[k-1], u[k-1], the reset signal at the previous hit).
  Eigen::VectorXd initial = Eigen::VectorXd::Zero(2 * width_ + 1);
  initial.head(width_) = x0_;
  DeclareDiscreteState(std::move(initial), settings.sample_time());
}

BlockType DiscreteIntegrator::Describe() {
  return DescribeBlock<DiscreteIntegrator>(
      Table(), BlockCategory::kDiscrete,
      "A sampled integrator: forward, backward or trapezoidal rule, limits, a reset input.",
      "y[k] = clip(y[k-1] + K T (now u[k] + previous u[k-1]), lower, upper), T = period;\n"
      "(now, previous) = (0, 1) forward, (1, 0) backward, (1/2, 1/2) trapezoidal;\n"
      "y[k] = x0 when the reset fires; y[-1] = x0, u[-1] = 0");
}

void DiscreteIntegrator::CalcOutput(int, const Context& context, VectorRef output) const {
  output = context.discrete_state().head(width_);
}

void DiscreteIntegrator::CalcDiscreteUpdate(const Context& context, VectorRef next_state) const {
  const auto state = context.discrete_state();
  const auto u = context.input(u_);
  const double reset = reset_input_ < 0 ? 0 : context.input_value(reset_input_);
  auto y = next_state.head(width_);
  if (ResetFires(reset_, state[2 * width_], reset)) {
    y = x0_;
  } else {
    y = (state.head(width_) +
         step_gain_ * (rule_.now * u + rule_.previous * state.segment(width_, width_)))
            .cwiseMax(lower_)
            .cwiseMin(upper_);
  }
  next_state.segment(width_, width_) = u;
  next_state[2 * width_] = reset;
}

}  // namespace blocksim
