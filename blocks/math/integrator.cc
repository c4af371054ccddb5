#include "blocks/math/integrator.h"

#include "blocks/parameter_checks.h"

namespace blocksim {
namespace {

constexpr char kType[] = "Integrator";

}  // namespace

Integrator::Integrator(Eigen::VectorXd x0) : Block(kType) {
  DeclareContinuousState(CheckNonEmpty(kType, std::move(x0), "x0"));
  DeclareInput("u", continuous_state_size());
  DeclareOutput("y", continuous_state_size(), "", Feedthrough::None());
}

Integrator::Integrator(double x0, int width)
    : Integrator(Eigen::VectorXd::Constant(CheckWidth(kType, width), x0)) {}

Integrator::Integrator(const Parameters& parameters)
    : Integrator(BroadcastInitial(kType, ToEigen(parameters.GetVector("x0")),
                                  CheckWidth(kType, parameters.GetInteger("width")), "x0")) {}

BlockType Integrator::Describe() {
  return {kType,
          "math",
          "Integrates its input from an initial value.",
          "dx/dt = u, x(0) = x0, y = x",
          {Vector("x0", std::vector<double>{0}, "",
                  "the initial value: one value for all elements, or one per element"),
           Integer("width", 1, "the width of u and y")},
          [](const Parameters& p) { return std::make_unique<Integrator>(p); }};
}

void Integrator::CalcOutput(int, const Context& context, VectorRef output) const {
  output = context.continuous_state();
}

void Integrator::CalcDerivatives(const Context& context, VectorRef derivatives) const {
  derivatives = context.input(0);
}

}  // namespace blocksim
