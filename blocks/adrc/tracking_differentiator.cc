#include "blocks/adrc/tracking_differentiator.h"

#include "blocks/parameter_rules.h"

namespace blocksim {

TrackingDifferentiator::TrackingDifferentiator(const ParameterRules& rules,
                                               const std::vector<double>& z0)
    : Block(rules.block_type()) {
  rules.Size("z0", z0.size(), 2, "z1(0) and z2(0)");
  DeclareInput("r");
  DeclareOutput("z1", 1, "", Feedthrough::None());
  DeclareOutput("z2", 1, "", Feedthrough::None());
  DeclareContinuousState(Eigen::Vector2d(rules.Finite("z0", z0[0]), rules.Finite("z0", z0[1])),
                         {"z1", "z2"});
}

ParameterSpec TrackingDifferentiator::InitialStateSpec() {
  return Vector("z0", std::vector<double>{0, 0}, "", "initial state (z1(0), z2(0))");
}

void TrackingDifferentiator::CalcOutput(int port, const Context& context, VectorRef output) const {
  output[0] = context.continuous_state()[port];
}

void TrackingDifferentiator::CalcDerivatives(const Context& context, VectorRef derivatives) const {
  const auto z = context.continuous_state();
  derivatives[0] = z[1];
  derivatives[1] = Acceleration(z[0] - context.input_value(kReference), z[1]);
}

}  // namespace blocksim
