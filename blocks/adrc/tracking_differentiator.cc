#include "blocks/adrc/tracking_differentiator.h"

#include "blocks/parameter_checks.h"

namespace blocksim {

TrackingDifferentiator::TrackingDifferentiator(const std::string& type,
                                               const std::vector<double>& z0)
    : Block(type) {
  CheckSize(type, "z0", z0.size(), 2, "z1(0) and z2(0)");
  reference_ = DeclareInput("r");
  tracked_ = DeclareOutput("z1", 1, "", Feedthrough::None());
  DeclareOutput("z2", 1, "", Feedthrough::None());
  DeclareContinuousState(Eigen::Vector2d(z0[0], z0[1]), {"z1", "z2"});
}

void TrackingDifferentiator::CalcOutput(int port, const Context& context, VectorRef output) const {
  output[0] = context.continuous_state()[port == tracked_ ? 0 : 1];
}

void TrackingDifferentiator::CalcDerivatives(const Context& context, VectorRef derivatives) const {
  const auto z = context.continuous_state();
  derivatives[0] = z[1];
  derivatives[1] = Acceleration(z[0] - context.input_value(reference_), z[1]);
}

}  // namespace blocksim
