#include "blocks/math/transfer_function.h"

#include <algorithm>

#include "blocks/parameter_checks.h"

namespace blocksim {
namespace {

const ParameterTable<TransferFunctionSettings>& Table() {
  using S = TransferFunctionSettings;
  static const ParameterTable<S> table(
      "TransferFunction",
      {Field("numerator", &S::numerator, "", "numerator coefficients, highest power of s first"),
       Field("denominator", &S::denominator, "",
             "denominator coefficients, highest power of s first; the first is nonzero")});
  return table;
}

}  // namespace

TransferFunction::TransferFunction(const TransferFunctionSettings& settings)
    : StateSpace(Table().block_type(),
                 ControllableCanonicalForm(Table().Check(settings).numerator, settings.denominator),
                 {}) {}

BlockType TransferFunction::Describe() {
  return DescribeBlock<TransferFunction>(
      Table(), BlockCategory::kMath,
      "A proper SISO transfer function, realised in controllable canonical form.",
      "G(s) = (b_0 s^n + ... + b_n) / (a_0 s^n + ... + a_n), zero initial state");
}

StateSpaceMatrices TransferFunction::ControllableCanonicalForm(
    const std::vector<double>& numerator, const std::vector<double>& denominator) {
  const std::string& type = Table().block_type();
  if (denominator.empty()) {
    FailParameter(type, "denominator", "must have at least one coefficient, got none");
  }
  if (denominator.front() == 0) {
    FailParameter(type, "denominator", "must have a nonzero leading coefficient, got 0");
  }
  if (numerator.empty()) {
    FailParameter(type, "numerator", "must have at least one coefficient, got none");
  }
  // Leading zeros of the numerator do not count towards its degree.
  const auto leading_zeros = static_cast<Eigen::Index>(
      std::find_if(numerator.begin(), numerator.end(), [](double b) { return b != 0; }) -
      numerator.begin());
  const auto terms = static_cast<Eigen::Index>(numerator.size()) - leading_zeros;
  const auto n = static_cast<Eigen::Index>(denominator.size()) - 1;
  if (terms - 1 > n) {
    FailParameter(type, "numerator",
                  "must not have a higher degree than the denominator (" + std::to_string(n) +
                      ") for the transfer function to be proper, got degree " +
                      std::to_string(terms - 1));
  }
  // a[i] and b[i] are the coefficients of s^(n-i), normalised so that a[0] = 1.
  const double lead = denominator.front();
  const Eigen::VectorXd a = Eigen::Map<const Eigen::VectorXd>(denominator.data(), n + 1) / lead;
  Eigen::VectorXd b = Eigen::VectorXd::Zero(n + 1);
  b.tail(terms) = Eigen::Map<const Eigen::VectorXd>(numerator.data() + leading_zeros, terms) / lead;

  StateSpaceMatrices m{Eigen::MatrixXd::Zero(n, n), Eigen::MatrixXd::Zero(n, 1),
                       Eigen::MatrixXd::Zero(1, n), Eigen::MatrixXd::Constant(1, 1, b[0])};
  for (Eigen::Index i = 0; i + 1 < n; ++i) m.a(i, i + 1) = 1;
  for (Eigen::Index j = 0; j < n; ++j) {
    m.a(n - 1, j) = -a[n - j];
    m.c(0, j) = b[n - j] - a[n - j] * b[0];
  }
  if (n > 0) m.b(n - 1, 0) = 1;
  return m;
}

}  // namespace blocksim
