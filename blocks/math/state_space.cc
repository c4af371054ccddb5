#include "blocks/math/state_space.h"

#include <cmath>

#include "blocks/parameter_checks.h"

namespace blocksim {
namespace {

const ParameterTable<StateSpaceSettings>& Table() {
  using S = StateSpaceSettings;
  static const ParameterTable<S> table("StateSpace", StateSpaceFields<S>());
  return table;
}

using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

Eigen::MatrixXd FromRowMajor(const std::vector<double>& values, Eigen::Index rows,
                             Eigen::Index cols) {
  return Eigen::Map<const RowMajor>(values.data(), rows, cols);
}

// k with values.size() == n * k: the inputs of B or the outputs of C (values is not empty, as a
// required parameter).
Eigen::Index OtherDimension(const std::string& type, const std::vector<double>& values,
                            Eigen::Index n, const std::string& name, const std::string& shape) {
  const auto size = static_cast<Eigen::Index>(values.size());
  if (size % n != 0) {
    FailParameter(type, name,
                  "must have " + shape + " elements for n = " + std::to_string(n) +
                      " states, got " + std::to_string(size));
  }
  return size / n;
}

}  // namespace

StateSpaceMatrices MatricesFromSettings(const std::string& type, const StateSpaceSettings& s) {
  const auto n = static_cast<Eigen::Index>(std::lround(std::sqrt(static_cast<double>(s.A.size()))));
  if (n * n != static_cast<Eigen::Index>(s.A.size())) {
    FailParameter(type, "A",
                  "must have n * n elements for some n >= 1, got " + std::to_string(s.A.size()));
  }
  const Eigen::Index m = OtherDimension(type, s.B, n, "B", "n * m");
  const Eigen::Index p = OtherDimension(type, s.C, n, "C", "p * n");
  const bool zero_d = s.D.size() == 1 && s.D.front() == 0;
  if (!zero_d && static_cast<Eigen::Index>(s.D.size()) != p * m) {
    FailParameter(type, "D",
                  "must have p * m = " + std::to_string(p * m) + " elements or be 0, got " +
                      std::to_string(s.D.size()));
  }
  return {FromRowMajor(s.A, n, n), FromRowMajor(s.B, n, m), FromRowMajor(s.C, p, n),
          zero_d ? Eigen::MatrixXd::Zero(p, m) : FromRowMajor(s.D, p, m)};
}

StateSpace::StateSpace(const StateSpaceSettings& settings)
    : StateSpace(Table().block_type(),
                 MatricesFromSettings(Table().block_type(), Table().Check(settings)),
                 ToEigen(settings.x0)) {}

StateSpace::StateSpace(const std::string& type, StateSpaceMatrices matrices,
                       const Eigen::VectorXd& x0)
    : Block(type), matrices_(std::move(matrices)) {
  feedthrough_ = (matrices_.d.array() != 0).any();
  u_ = DeclareInput("u", static_cast<int>(matrices_.b.cols()));
  DeclareOutput("y", static_cast<int>(matrices_.c.rows()), "",
                feedthrough_ ? Feedthrough::All() : Feedthrough::None());
  const auto n = static_cast<int>(matrices_.a.rows());
  DeclareContinuousState(x0.size() == 0 ? Eigen::VectorXd::Zero(n)
                                        : BroadcastInitial(type, x0, n, "x0"));
}

BlockType StateSpace::Describe() {
  return DescribeBlock<StateSpace>(
      Table(), BlockCategory::kMath,
      "A linear time-invariant system dx/dt = A x + B u, y = C x + D u.",
      "dx/dt = A x + B u, y = C x + D u, x(0) = x0; A n x n, B n x m, C p x n, D p x m",
      // 1 / (s + 1).
      {{"A", std::vector<double>{-1}},
       {"B", std::vector<double>{1}},
       {"C", std::vector<double>{1}}});
}

void StateSpace::CalcOutput(int, const Context& context, VectorRef output) const {
  output.noalias() = matrices_.c * context.continuous_state();
  if (feedthrough_) output.noalias() += matrices_.d * context.input(u_);
}

void StateSpace::CalcDerivatives(const Context& context, VectorRef derivatives) const {
  derivatives.noalias() = matrices_.a * context.continuous_state();
  derivatives.noalias() += matrices_.b * context.input(u_);
}

}  // namespace blocksim
