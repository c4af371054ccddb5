#include "blocks/discrete/discrete_state_space.h"

#include "blocks/parameter_checks.h"

namespace blocksim {
namespace {

const ParameterTable<DiscreteStateSpaceSettings>& Table() {
  using S = DiscreteStateSpaceSettings;
  static const ParameterTable<S> table("DiscreteStateSpace", WithSampleTime(StateSpaceFields<S>()));
  return table;
}

}  // namespace

DiscreteStateSpace::DiscreteStateSpace(const DiscreteStateSpaceSettings& settings)
    : DiscreteStateSpace(Table().block_type(),
                         MatricesFromSettings(Table().block_type(), Table().Check(settings)),
                         ToEigen(settings.x0), settings.sample_time()) {}

DiscreteStateSpace::DiscreteStateSpace(const std::string& type, StateSpaceMatrices matrices,
                                       const Eigen::VectorXd& x0, SampleTime sample_time)
    : Block(type), matrices_(std::move(matrices)), n_(static_cast<int>(matrices_.a.rows())) {
  u_ = DeclareInput("u", static_cast<int>(matrices_.b.cols()));
  const auto p = static_cast<int>(matrices_.c.rows());
  DeclareOutput("y", p, "", Feedthrough::None());
  const Eigen::VectorXd x =
      x0.size() == 0 ? Eigen::VectorXd::Zero(n_) : BroadcastInitial(type, x0, n_, "x0");
  Eigen::VectorXd initial(n_ + p);
  initial << x, matrices_.c * x;
  std::vector<std::string> names;
  for (int i = 1; i <= n_; ++i) names.push_back("x" + std::to_string(i));
  for (int i = 1; i <= p; ++i) names.push_back("y" + std::to_string(i));
  DeclareDiscreteState(std::move(initial), sample_time, std::move(names));
}

BlockType DiscreteStateSpace::Describe() {
  return DescribeBlock<DiscreteStateSpace>(
      Table(), BlockCategory::kDiscrete,
      "A linear discrete-time system x[k+1] = A x[k] + B u[k], y[k] = C x[k] + D u[k].",
      "at t_k = offset + k * period: y[k] = C x[k] + D u[k], x[k+1] = A x[k] + B u[k];\n"
      "x[0] = x0; y[k] held until the next hit (C x0 before the first)",
      // x[k+1] = 0.5 x[k] + u[k], y = x.
      {{"A", std::vector<double>{0.5}},
       {"B", std::vector<double>{1}},
       {"C", std::vector<double>{1}}});
}

void DiscreteStateSpace::CalcOutput(int, const Context& context, VectorRef output) const {
  output = context.discrete_state().tail(output.size());
}

void DiscreteStateSpace::CalcDiscreteUpdate(const Context& context, VectorRef next_state) const {
  const auto x = context.discrete_state().head(n_);
  const auto u = context.input(u_);
  auto next_x = next_state.head(n_);
  auto y = next_state.tail(next_state.size() - n_);
  y.noalias() = matrices_.c * x;
  y.noalias() += matrices_.d * u;
  next_x.noalias() = matrices_.a * x;
  next_x.noalias() += matrices_.b * u;
}

}  // namespace blocksim
