#include "blocks/math/integrator.h"

#include "blocks/parameter_checks.h"

namespace blocksim {
namespace {

const ParameterTable<IntegratorSettings>& Table() {
  using S = IntegratorSettings;
  static const ParameterTable<S> table(
      "Integrator",
      {Field("x0", &S::x0, "", "the initial value: one value for all elements, or one per element"),
       Field("width", &S::width, "", "the width of u and y").Rule(PortWidth())});
  return table;
}

}  // namespace

Integrator::Integrator(const IntegratorSettings& settings) : Block(Table().block_type()) {
  const IntegratorSettings& s = Table().Check(settings);
  DeclareContinuousState(BroadcastInitial(type(), ToEigen(s.x0), s.width, "x0"));
  u_ = DeclareInput("u", s.width);
  DeclareOutput("y", s.width, "", Feedthrough::None());
}

BlockType Integrator::Describe() {
  return DescribeBlock<Integrator>(Table(), BlockCategory::kMath,
                                   "Integrates its input from an initial value.",
                                   "dx/dt = u, x(0) = x0, y = x");
}

void Integrator::CalcOutput(int, const Context& context, VectorRef output) const {
  output = context.continuous_state();
}

void Integrator::CalcDerivatives(const Context& context, VectorRef derivatives) const {
  derivatives = context.input(u_);
}

}  // namespace blocksim
