#include "blocks/discrete/discrete_transfer_function.h"

#include <algorithm>

#include "blocks/parameter_checks.h"

namespace blocksim {
namespace {

const ParameterTable<DiscreteTransferFunctionSettings>& Table() {
  using S = DiscreteTransferFunctionSettings;
  static const ParameterTable<S> table(
      "DiscreteTransferFunction",
      WithSampleTime<S>(
          {Field("numerator", &S::numerator, "", "numerator coefficients of z^0, z^-1, ..."),
           Field("denominator", &S::denominator, "",
                 "denominator coefficients of z^0, z^-1, ...; the first is nonzero")}));
  return table;
}

}  // namespace

DiscreteTransferFunction::DiscreteTransferFunction(const DiscreteTransferFunctionSettings& settings)
    : DiscreteStateSpace(
          Table().block_type(),
          DirectFormRealisation(Table().block_type(), Table().Check(settings).numerator,
                                settings.denominator),
          {}, settings.sample_time()) {}

BlockType DiscreteTransferFunction::Describe() {
  return DescribeBlock<DiscreteTransferFunction>(
      Table(), BlockCategory::kDiscrete,
      "A SISO discrete transfer function in powers of z^-1, from rest.",
      "H(z) = (b_0 + b_1 z^-1 + ... + b_N z^-N) / (a_0 + a_1 z^-1 + ... + a_N z^-N):\n"
      "a_0 y[k] = sum_i b_i u[k-i] - sum_(i>=1) a_i y[k-i] at t_k = offset + k * period");
}

StateSpaceMatrices DiscreteTransferFunction::DirectFormRealisation(
    const std::string& type, const std::vector<double>& numerator,
    const std::vector<double>& denominator) {
  if (numerator.empty()) {
    FailParameter(type, "numerator", "must have at least one coefficient, got none");
  }
  if (denominator.empty() || denominator.front() == 0) {
    FailParameter(type, "denominator",
                  "must have a nonzero first coefficient (a_0), got " +
                      std::string(denominator.empty() ? "none" : "0"));
  }
  const auto n = static_cast<Eigen::Index>(std::max(numerator.size(), denominator.size())) - 1;
  // a[i] and b[i] are the coefficients of z^-i, normalised so that a[0] = 1.
  Eigen::VectorXd a = Eigen::VectorXd::Zero(n + 1);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(n + 1);
  a.head(static_cast<Eigen::Index>(denominator.size())) = ToEigen(denominator);
  b.head(static_cast<Eigen::Index>(numerator.size())) = ToEigen(numerator);
  b /= a[0];
  a /= a[0];

  StateSpaceMatrices m{Eigen::MatrixXd::Zero(n, n), Eigen::MatrixXd::Zero(n, 1),
                       Eigen::MatrixXd::Zero(1, n), Eigen::MatrixXd::Constant(1, 1, b[0])};
  for (Eigen::Index i = 0; i < n; ++i) {
    m.a(i, 0) = -a[i + 1];
    if (i + 1 < n) m.a(i, i + 1) = 1;
    m.b(i, 0) = b[i + 1] - a[i + 1] * b[0];
  }
  if (n > 0) m.c(0, 0) = 1;
  return m;
}

}  // namespace blocksim
