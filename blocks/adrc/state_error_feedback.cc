#include "blocks/adrc/state_error_feedback.h"

#include "blocks/parameter_rules.h"

namespace blocksim {

StateErrorFeedback::StateErrorFeedback(const ParameterRules& rules) : Block(rules.block_type()) {
  DeclareInput("z1");
  DeclareInput("z2");
  DeclareInput("xhat", kEstimateWidth);
  DeclareOutput("u0", 1, "", Feedthrough::All());
}

void StateErrorFeedback::CalcOutput(int, const Context& context, VectorRef output) const {
  const auto xhat = context.input(kEstimate);
  output[0] =
      Law(context.input_value(kTracked) - xhat[0], context.input_value(kDerivative) - xhat[1]);
}

}  // namespace blocksim
