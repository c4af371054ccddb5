#include "blocks/discrete/zero_order_hold.h"

#include "blocks/parameter_checks.h"

namespace blocksim {
namespace {

constexpr char kType[] = "ZeroOrderHold";

}  // namespace

ZeroOrderHold::ZeroOrderHold(double period, double offset, int width) : Block(kType) {
  DeclareInput("u", CheckWidth(kType, width));
  DeclareOutput("y", width, "", Feedthrough::None());
  DeclareDiscreteState(Eigen::VectorXd::Zero(width), CheckSampleTime(kType, period, offset));
}

ZeroOrderHold::ZeroOrderHold(const Parameters& parameters)
    : ZeroOrderHold(parameters.GetNumber("period"), parameters.GetNumber("offset"),
                    parameters.GetInteger("width")) {}

BlockType ZeroOrderHold::Describe() {
  return {kType,
          "discrete",
          "Samples its input every period and holds the sample until the next.",
          "at t_k = offset + k * period: x = u(t_k); y = x (0 before the first hit)",
          {Number("period", 0.1, "s", "the time between samples"),
           Number("offset", 0.0, "s", "the time of the first sample"),
           Integer("width", 1, "the width of u and y")},
          [](const Parameters& p) { return std::make_unique<ZeroOrderHold>(p); }};
}

void ZeroOrderHold::CalcOutput(int, const Context& context, VectorRef output) const {
  output = context.discrete_state();
}

void ZeroOrderHold::CalcDiscreteUpdate(const Context& context, VectorRef next_state) const {
  next_state = context.input(0);
}

}  // namespace blocksim
