#include "blocks/math/integrator.h"

#include <cmath>

#include "blocks/parameter_checks.h"
#include "core/base/numbers.h"

namespace blocksim {
namespace {

const ParameterTable<IntegratorSettings>& Table() {
  using S = IntegratorSettings;
  static const ParameterTable<S> table(
      "Integrator",
      {Field("x0", &S::x0, "", "the initial value: one value for all elements, or one per element"),
       Field("width", &S::width, "", "the width of u and y").Rule(PortWidth()),
       Field("reset", &S::reset, "", "reset x when input reset crosses zero in this direction")
           .Rule(ResetCrossing::Directions())
           .Structural(),
       Field("reset_value", &S::reset_value, "",
             "what x is reset to: the parameter x0, or the input xr")
           .Rule(OneOf({"x0", "input"}))
           .Structural(),
       Field("lower", &S::lower, "", "the lower limit of x (may be -inf)").Rule(NotNan()),
       Field("upper", &S::upper, "", "the upper limit of x (may be inf)").Rule(NotNan())});
  return table;
}

constexpr int kCrossingsPerElement = 3;  // x - upper, x - lower, u

}  // namespace

Integrator::Integrator(const IntegratorSettings& settings)
    : Block(Table().block_type()), settings_(Table().Check(settings)), trigger_(settings_.reset) {
  const IntegratorSettings& s = settings_;
  x0_ = BroadcastInitial(type(), ToEigen(s.x0), s.width, "x0");
  if (!(s.lower < s.upper)) {
    FailParameter(type(), "lower",
                  "must be below upper, got lower = " + FormatNumber(s.lower) +
                      " and upper = " + FormatNumber(s.upper));
  }
  if (x0_.minCoeff() < s.lower || x0_.maxCoeff() > s.upper) {
    FailParameter(type(), "x0",
                  "must lie within [lower, upper] = [" + FormatNumber(s.lower) + ", " +
                      FormatNumber(s.upper) + "]");
  }
  if (s.reset == "none" && s.reset_value == "input") {
    FailParameter(type(), "reset_value", "= input needs a reset direction (parameter reset)");
  }
  DeclareContinuousState(x0_);
  u_ = DeclareInput("u", s.width);
  if (trigger_.enabled()) reset_ = DeclareInput("reset");
  if (s.reset_value == "input") xr_ = DeclareInput("xr", s.width);
  DeclareOutput("y", s.width, "", Feedthrough::None());
  trigger_crossing_ = limited() ? kCrossingsPerElement * s.width : 0;
  const int crossings = trigger_crossing_ + (reset_ >= 0 ? 1 : 0);
  if (crossings > 0) {
    DeclareZeroCrossings(crossings);
    DeclareStateReset();
  }
}

BlockType Integrator::Describe() {
  return DescribeBlock<Integrator>(
      Table(), BlockCategory::kMath,
      "Integrates its input from an initial value; optionally reset by a trigger and held "
      "within limits.",
      "dx/dt = u (0 while held at a limit), x(0) = x0, y = x; x jumps to x0 or xr when reset "
      "crosses zero");
}

bool Integrator::limited() const {
  return std::isfinite(settings_.lower) || std::isfinite(settings_.upper);
}

bool Integrator::HeldAtUpper(const Context& context, int element) const {
  const int k = kCrossingsPerElement * element;
  return context.mode(k) >= 0 && context.mode(k + 2) > 0;
}

bool Integrator::HeldAtLower(const Context& context, int element) const {
  const int k = kCrossingsPerElement * element;
  return context.mode(k + 1) <= 0 && context.mode(k + 2) < 0;
}

void Integrator::CalcOutput(int, const Context& context, VectorRef output) const {
  output = context.continuous_state();
}

void Integrator::CalcDerivatives(const Context& context, VectorRef derivatives) const {
  derivatives = context.input(u_);
  if (!limited()) return;
  for (int i = 0; i < settings_.width; ++i) {
    if (HeldAtUpper(context, i) || HeldAtLower(context, i)) derivatives[i] = 0;
  }
}

void Integrator::CalcZeroCrossings(const Context& context, VectorRef functions) const {
  if (limited()) {
    const ConstVectorRef x = context.continuous_state();
    const ConstVectorRef u = context.input(u_);
    for (int i = 0; i < settings_.width; ++i) {
      const int k = kCrossingsPerElement * i;
      functions[k] = x[i] - settings_.upper;
      functions[k + 1] = x[i] - settings_.lower;
      functions[k + 2] = u[i];
    }
  }
  if (reset_ >= 0) functions[trigger_crossing_] = context.input_value(reset_);
}

bool Integrator::CalcStateReset(const Context& context, VectorRef state) const {
  if (reset_ >= 0 && trigger_.Fired(context, trigger_crossing_)) {
    if (xr_ >= 0) {
      state = context.input(xr_);
    } else {
      state = x0_;
    }
    state = state.cwiseMax(settings_.lower).cwiseMin(settings_.upper);
    return true;
  }
  if (!limited()) return false;
  bool jumped = false;
  for (int i = 0; i < settings_.width; ++i) {
    const double limit = HeldAtUpper(context, i)   ? settings_.upper
                         : HeldAtLower(context, i) ? settings_.lower
                                                   : state[i];
    jumped = jumped || limit != state[i];
    state[i] = limit;
  }
  return jumped;
}

}  // namespace blocksim
