#include "blocks/adrc/state_error_feedback.h"

namespace blocksim {

StateErrorFeedback::StateErrorFeedback(const std::string& type)
    : Block(type),
      tracked_(DeclareInput("z1")),
      derivative_(DeclareInput("z2")),
      estimate_(DeclareInput("xhat", 3)) {  // (xhat1, xhat2, xhat3) of a second-order observer
  DeclareOutput("u0", 1, "", Feedthrough::All());
}

void StateErrorFeedback::CalcOutput(int, const Context& context, VectorRef output) const {
  const auto xhat = context.input(estimate_);
  output[0] =
      Law(context.input_value(tracked_) - xhat[0], context.input_value(derivative_) - xhat[1]);
}

}  // namespace blocksim
