#include "blocks/discrete/zero_order_hold.h"

namespace blocksim {
namespace {

const ParameterTable<ZeroOrderHoldSettings>& Table() {
  using S = ZeroOrderHoldSettings;
  static const ParameterTable<S> table(
      "ZeroOrderHold",
      {Field("period", &S::period, "s", "the time between samples").Rule(Positive()),
       Field("offset", &S::offset, "s", "the time of the first sample").Rule(NonNegative()),
       Field("width", &S::width, "", "the width of u and y").Rule(PortWidth())});
  return table;
}

}  // namespace

ZeroOrderHold::ZeroOrderHold(const ZeroOrderHoldSettings& settings)
    : Block(Table().block_type()), u_(DeclareInput("u", Table().Check(settings).width)) {
  DeclareOutput("y", settings.width, "", Feedthrough::None());
  DeclareDiscreteState(Eigen::VectorXd::Zero(settings.width), {settings.period, settings.offset});
}

BlockType ZeroOrderHold::Describe() {
  return DescribeBlock<ZeroOrderHold>(
      Table(), BlockCategory::kDiscrete,
      "Samples its input every period and holds the sample until the next.",
      "at t_k = offset + k * period: x = u(t_k); y = x (0 before the first hit)");
}

void ZeroOrderHold::CalcOutput(int, const Context& context, VectorRef output) const {
  output = context.discrete_state();
}

void ZeroOrderHold::CalcDiscreteUpdate(const Context& context, VectorRef next_state) const {
  next_state = context.input(u_);
}

}  // namespace blocksim
