#include "blocks/math/state_space.h"

#include <cmath>

#include "blocks/parameter_checks.h"

namespace blocksim {
namespace {

constexpr char kType[] = "StateSpace";

std::string Shape(const Eigen::MatrixXd& m) {
  return std::to_string(m.rows()) + " x " + std::to_string(m.cols());
}

StateSpaceMatrices CheckShapes(const std::string& type, StateSpaceMatrices m) {
  const std::string n = std::to_string(m.a.rows());
  if (m.a.cols() != m.a.rows()) FailParameter(type, "A", "must be square, got " + Shape(m.a));
  if (m.b.rows() != m.a.rows() || m.b.cols() < 1) {
    FailParameter(type, "B",
                  "must be n x m with n = " + n + " states and m >= 1 inputs, got " + Shape(m.b));
  }
  if (m.c.cols() != m.a.rows() || m.c.rows() < 1) {
    FailParameter(type, "C",
                  "must be p x n with n = " + n + " states and p >= 1 outputs, got " + Shape(m.c));
  }
  if (m.d.rows() != m.c.rows() || m.d.cols() != m.b.cols()) {
    FailParameter(type, "D",
                  "must be p x m = " + std::to_string(m.c.rows()) + " x " +
                      std::to_string(m.b.cols()) + ", got " + Shape(m.d));
  }
  return m;
}

using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

Eigen::MatrixXd FromRowMajor(const std::vector<double>& values, Eigen::Index rows,
                             Eigen::Index cols) {
  return Eigen::Map<const RowMajor>(values.data(), rows, cols);
}

// k >= 1 with values.size() == n * k: the inputs of B or the outputs of C.
Eigen::Index OtherDimension(const std::vector<double>& values, Eigen::Index n,
                            const std::string& name, const std::string& shape) {
  const auto size = static_cast<Eigen::Index>(values.size());
  if (size == 0 || size % n != 0) {
    FailParameter(kType, name,
                  "must have " + shape + " elements for n = " + std::to_string(n) +
                      " states, got " + std::to_string(size));
  }
  return size / n;
}

StateSpaceMatrices FromParameters(const Parameters& parameters) {
  const std::vector<double> a = parameters.GetVector("A");
  const auto n = static_cast<Eigen::Index>(std::lround(std::sqrt(static_cast<double>(a.size()))));
  if (n < 1 || n * n != static_cast<Eigen::Index>(a.size())) {
    FailParameter(kType, "A",
                  "must have n * n elements for some n >= 1, got " + std::to_string(a.size()));
  }
  const std::vector<double> b = parameters.GetVector("B");
  const std::vector<double> c = parameters.GetVector("C");
  const std::vector<double> d = parameters.GetVector("D");
  const Eigen::Index m = OtherDimension(b, n, "B", "n * m");
  const Eigen::Index p = OtherDimension(c, n, "C", "p * n");
  const bool zero_d = d.size() == 1 && d.front() == 0;
  if (!zero_d && static_cast<Eigen::Index>(d.size()) != p * m) {
    FailParameter(kType, "D",
                  "must have p * m = " + std::to_string(p * m) + " elements or be 0, got " +
                      std::to_string(d.size()));
  }
  return {FromRowMajor(a, n, n), FromRowMajor(b, n, m), FromRowMajor(c, p, n),
          zero_d ? Eigen::MatrixXd::Zero(p, m) : FromRowMajor(d, p, m)};
}

}  // namespace

StateSpace::StateSpace(StateSpaceMatrices matrices, const Eigen::VectorXd& x0)
    : StateSpace(kType, std::move(matrices), x0) {}

StateSpace::StateSpace(const std::string& type, StateSpaceMatrices matrices,
                       const Eigen::VectorXd& x0)
    : Block(type), matrices_(CheckShapes(type, std::move(matrices))) {
  feedthrough_ = (matrices_.d.array() != 0).any();
  DeclareInput("u", static_cast<int>(matrices_.b.cols()));
  DeclareOutput("y", static_cast<int>(matrices_.c.rows()), "",
                feedthrough_ ? Feedthrough::All() : Feedthrough::None());
  const auto n = static_cast<int>(matrices_.a.rows());
  DeclareContinuousState(x0.size() == 0 ? Eigen::VectorXd::Zero(n)
                                        : BroadcastInitial(type, x0, n, "x0"));
}

StateSpace::StateSpace(const Parameters& parameters)
    : StateSpace(FromParameters(parameters), ToEigen(parameters.GetVector("x0"))) {}

BlockType StateSpace::Describe() {
  return {kType,
          "math",
          "A linear time-invariant system dx/dt = A x + B u, y = C x + D u.",
          "dx/dt = A x + B u, y = C x + D u, x(0) = x0; A n x n, B n x m, C p x n, D p x m",
          {Vector("A", std::nullopt, "", "the n x n state matrix, row-major"),
           Vector("B", std::nullopt, "", "the n x m input matrix, row-major"),
           Vector("C", std::nullopt, "", "the p x n output matrix, row-major"),
           Vector("D", std::vector<double>{0}, "",
                  "the p x m feedthrough matrix, row-major; 0 for none"),
           Vector("x0", std::vector<double>{0}, "",
                  "the initial state: one value for every state, or n values")},
          [](const Parameters& p) { return std::make_unique<StateSpace>(p); }};
}

void StateSpace::CalcOutput(int, const Context& context, VectorRef output) const {
  output.noalias() = matrices_.c * context.continuous_state();
  if (feedthrough_) output.noalias() += matrices_.d * context.input(0);
}

void StateSpace::CalcDerivatives(const Context& context, VectorRef derivatives) const {
  derivatives.noalias() = matrices_.a * context.continuous_state();
  derivatives.noalias() += matrices_.b * context.input(0);
}

}  // namespace blocksim
