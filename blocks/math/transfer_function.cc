#include "blocks/math/transfer_function.h"

#include <algorithm>

#include "blocks/parameter_checks.h"

namespace blocksim {
namespace {

constexpr char kType[] = "TransferFunction";

}  // namespace

TransferFunction::TransferFunction(const std::vector<double>& numerator,
                                   const std::vector<double>& denominator)
    : StateSpace(kType, ControllableCanonicalForm(numerator, denominator), {}) {}

TransferFunction::TransferFunction(const Parameters& parameters)
    : TransferFunction(parameters.GetVector("numerator"), parameters.GetVector("denominator")) {}

BlockType TransferFunction::Describe() {
  return {kType,
          "math",
          "A proper SISO transfer function, realised in controllable canonical form.",
          "G(s) = (b_0 s^n + ... + b_n) / (a_0 s^n + ... + a_n), zero initial state",
          {Vector("numerator", std::vector<double>{1}, "",
                  "numerator coefficients, highest power of s first"),
           Vector("denominator", std::vector<double>{1, 1}, "",
                  "denominator coefficients, highest power of s first; the first is nonzero")},
          [](const Parameters& p) { return std::make_unique<TransferFunction>(p); }};
}

StateSpaceMatrices TransferFunction::ControllableCanonicalForm(
    const std::vector<double>& numerator, const std::vector<double>& denominator) {
  if (denominator.empty()) {
    FailParameter(kType, "denominator", "must have at least one coefficient, got none");
  }
  if (denominator.front() == 0) {
    FailParameter(kType, "denominator", "must have a nonzero leading coefficient, got 0");
  }
  if (numerator.empty()) {
    FailParameter(kType, "numerator", "must have at least one coefficient, got none");
  }
  // Leading zeros of the numerator do not count towards its degree.
  const auto leading_zeros = static_cast<Eigen::Index>(
      std::find_if(numerator.begin(), numerator.end(), [](double b) { return b != 0; }) -
      numerator.begin());
  const auto terms = static_cast<Eigen::Index>(numerator.size()) - leading_zeros;
  const auto n = static_cast<Eigen::Index>(denominator.size()) - 1;
  if (terms - 1 > n) {
    FailParameter(kType, "numerator",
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
