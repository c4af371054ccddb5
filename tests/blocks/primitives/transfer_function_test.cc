#include "blocks/math/transfer_function.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "blocks/standard_blocks.h"
#include "core/block_harness.h"
#include "tests/blocks/block_test_util.h"

namespace blocksim {
namespace {

using testing::ExpectParameterError;
using testing::ExpectVectorNear;
using testing::Vec;

// numerator / denominator, coefficients from the highest power of s down.
TransferFunctionSettings Ratio(std::vector<double> numerator, std::vector<double> denominator) {
  return {.numerator = std::move(numerator), .denominator = std::move(denominator)};
}

double Polynomial(const std::vector<double>& coefficients, double s) {
  double value = 0;
  for (double c : coefficients) value = value * s + c;  // Horner, highest power first
  return value;
}

// C (s I - A)^-1 B + D at a real s.
double Evaluate(const StateSpaceMatrices& m, double s) {
  const Eigen::Index n = m.a.rows();
  const Eigen::MatrixXd resolvent = s * Eigen::MatrixXd::Identity(n, n) - m.a;
  return (m.c * resolvent.lu().solve(m.b) + m.d)(0, 0);
}

TEST(TransferFunction, FirstOrderLag) {
  // 1 / (s + 1): x' = -x + u, y = x.
  const TransferFunction lag(Ratio({1}, {1, 1}));
  EXPECT_EQ(lag.type(), "TransferFunction");
  EXPECT_FALSE(lag.output_port(0).feedthrough.DependsOn(0));
  BlockHarness h(lag);
  h.SetContinuousState(Vec({2})).SetInput(0, 5.0);
  ExpectVectorNear(h.Derivatives(), Vec({3}));  // -2 + 5
  EXPECT_EQ(h.OutputValue(0), 2);
}

TEST(TransferFunction, ControllableCanonicalFormOfASecondOrderSystem) {
  // (2 s + 3) / (s^2 + 3 s + 2): a = [1 3 2], b = [0 2 3], so A = [0 1; -2 -3], B = [0; 1],
  // C = [b_2 - a_2 b_0, b_1 - a_1 b_0] = [3, 2], D = 0.
  const StateSpaceMatrices m = TransferFunction::ControllableCanonicalForm({2, 3}, {1, 3, 2});
  ExpectVectorNear(m.a.reshaped<Eigen::RowMajor>(), Vec({0, 1, -2, -3}));
  ExpectVectorNear(m.b.reshaped(), Vec({0, 1}));
  ExpectVectorNear(m.c.reshaped(), Vec({3, 2}));
  EXPECT_EQ(m.d(0, 0), 0);
}

TEST(TransferFunction, BiproperHasFeedthroughAndIsNormalised) {
  // (s + 3) / (2 s + 2) = (0.5 s + 1.5) / (s + 1) = 0.5 + 1 / (s + 1): A = [-1], B = [1], C = [1],
  // D = [0.5].
  const TransferFunction g(Ratio({1, 3}, {2, 2}));
  EXPECT_TRUE(g.output_port(0).feedthrough.DependsOn(0));
  const StateSpaceMatrices& m = g.matrices();
  EXPECT_EQ(m.a(0, 0), -1);
  EXPECT_EQ(m.c(0, 0), 1);
  EXPECT_EQ(m.d(0, 0), 0.5);
  // y = x + 0.5 u = 2 + 0.5 * 4 = 4
  EXPECT_EQ(BlockHarness(g).SetContinuousState(Vec({2})).SetInput(0, 4.0).OutputValue(0), 4);
}

TEST(TransferFunction, RealisationReproducesTheTransferFunction) {
  // A third-order example checked at several real s away from the poles.
  const std::vector<double> numerator = {1, -2, 3};
  const std::vector<double> denominator = {2, 5, 4, 1};
  const StateSpaceMatrices m = TransferFunction::ControllableCanonicalForm(numerator, denominator);
  for (double s : {0.0, 0.7, 2.0, -3.5}) {
    EXPECT_NEAR(Evaluate(m, s), Polynomial(numerator, s) / Polynomial(denominator, s), 1e-12)
        << "s = " << s;
  }
}

TEST(TransferFunction, LeadingNumeratorZerosAreDropped) {
  const TransferFunction g(Ratio({0, 0, 1}, {1, 1}));  // 1 / (s + 1)
  EXPECT_FALSE(g.output_port(0).feedthrough.DependsOn(0));
  EXPECT_EQ(g.continuous_state_size(), 1);
}

TEST(TransferFunction, ZeroNumeratorGivesZero) {
  const TransferFunction g(Ratio({0}, {1, 2}));  // 0 / (s + 2)
  EXPECT_EQ(BlockHarness(g).SetContinuousState(Vec({3})).SetInput(0, 5.0).OutputValue(0), 0);
}

TEST(TransferFunction, ConstantDenominatorIsAPureGain) {
  const auto g = StandardBlocks().Make(
      "TransferFunction",
      {{"numerator", std::vector<double>{4}}, {"denominator", std::vector<double>{2}}});
  EXPECT_EQ(g->continuous_state_size(), 0);
  EXPECT_EQ(BlockHarness(*g).SetInput(0, 3.0).OutputValue(0), 6);  // 4 / 2 * 3
}

TEST(TransferFunction, RejectsBadPolynomials) {
  ExpectParameterError([] { TransferFunction(Ratio({1}, {})); }, "denominator",
                       "at least one coefficient");
  ExpectParameterError(
      [] {
        TransferFunction(Ratio({1}, {0, 1}));
      },
      "denominator", "nonzero leading coefficient");
  ExpectParameterError(
      [] {
        TransferFunction(Ratio({}, {1, 1}));
      },
      "numerator", "at least one coefficient");
  ExpectParameterError([] { TransferFunction(Ratio({1, 0, 0}, {1, 1})); }, "numerator", "proper");
}

TEST(TransferFunction, RejectsCoefficientsThatAreNotFinite) {
  ExpectParameterError(
      [] {
        TransferFunction(Ratio({NAN}, {1, 1}));
      },
      "numerator", "must be finite in every element, got [nan]");
  ExpectParameterError(
      [] {
        TransferFunction(Ratio({1}, {1, INFINITY}));
      },
      "denominator", "must be finite in every element, got [1 inf]");
}

}  // namespace
}  // namespace blocksim
