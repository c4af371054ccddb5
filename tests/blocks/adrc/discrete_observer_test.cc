// The sampled ADRC blocks: the ZOH discretisation and current-estimator gain of the discrete
// observers against closed forms and the eigenvalues they must have, the exactness of the
// prediction on the chain of integrators it models, and the step of the sampled differentiator.

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "blocks/adrc/discrete_leso.h"
#include "blocks/adrc/discrete_nleso.h"
#include "blocks/adrc/discrete_sond.h"
#include "core/block_harness.h"
#include "tests/blocks/block_test_util.h"

namespace blocksim {
namespace {

using testing::Vec;

// The error dynamics of the current estimator: e[k] = (I - L C) Ad e[k-1].
Eigen::MatrixXd ErrorMatrix(const DiscreteEsoMatrices& m) {
  const Eigen::Index n = m.ad.rows();
  Eigen::MatrixXd lc = Eigen::MatrixXd::Zero(n, n);
  lc.col(0) = m.l;
  return (Eigen::MatrixXd::Identity(n, n) - lc) * m.ad;
}

Eigen::VectorXd BandwidthGains(int order, double w0) {
  Eigen::VectorXd g(order + 1);
  for (int i = 1; i <= order + 1; ++i) g[i - 1] = Binomial(order + 1, i) * std::pow(w0, i);
  return g;
}

TEST(DiscreteEso, SecondOrderGainIsTheClosedForm) {
  // n = 2, all poles at z0 = exp(-w0 T): L = (1 - z0^3, 3/2 (1 - z0)^2 (1 + z0) / T,
  // (1 - z0)^3 / T^2).
  for (double period : {1e-2, 1e-3, 2e-4, 5e-5}) {
    SCOPED_TRACE(period);
    const double z0 = std::exp(-35 * period);
    const DiscreteEsoMatrices m = DiscreteEso::Discretise(2, 1.75, BandwidthGains(2, 35), period);
    const Eigen::Vector3d expected(1 - std::pow(z0, 3),
                                   1.5 * std::pow(1 - z0, 2) * (1 + z0) / period,
                                   std::pow(1 - z0, 3) / (period * period));
    // To rounding: L_3 ~ (w0 T)^3 / T^2 comes from entries of exp(error T) of size (w0 T)^3.
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(m.l[i] / expected[i], 1, 1e-7) << "L" << i + 1;
    // The ZOH of x1' = x2, x2' = x3 + b0 u: Ad = [1 T T^2/2; 0 1 T; 0 0 1], Bd = b0 (T^2/2, T, 0).
    Eigen::Matrix3d ad;
    ad << 1, period, period * period / 2, 0, 1, period, 0, 0, 1;
    testing::ExpectVectorNear(m.ad.reshaped(), ad.reshaped(), 1e-15);
    testing::ExpectVectorNear(m.bd, 1.75 * Vec({period * period / 2, period, 0}), 1e-15);
  }
}

TEST(DiscreteEso, EveryErrorPoleAtTheMappedBandwidthForAnyOrder) {
  // det(z I - (I - L C) Ad) = (z - exp(-w0 T))^(n+1), checked at points where neither side is
  // small (the repeated root makes eigenvalues themselves inaccurate).
  for (int order = 1; order <= 5; ++order) {
    SCOPED_TRACE(order);
    const double period = 1e-3, z0 = std::exp(-35 * period);
    const Eigen::MatrixXd error =
        ErrorMatrix(DiscreteEso::Discretise(order, 2, BandwidthGains(order, 35), period));
    for (double z : {-1.0, 0.0, 0.5, 1.5, 2.0}) {
      const Eigen::MatrixXd shifted = z * Eigen::MatrixXd::Identity(order + 1, order + 1) - error;
      EXPECT_NEAR(shifted.determinant() / std::pow(z - z0, order + 1), 1, 1e-9) << "z = " << z;
    }
  }
}

TEST(DiscreteEso, DistinctPolesMapByTheExponential) {
  // Gains of (s + 10)(s + 20)(s + 30) = s^3 + 60 s^2 + 1100 s + 6000: the discrete error
  // poles are exp(-10 T), exp(-20 T), exp(-30 T).
  const double period = 2e-3;
  const Eigen::MatrixXd error =
      ErrorMatrix(DiscreteEso::Discretise(2, 1, Vec({60, 1100, 6000}), period));
  Eigen::VectorXd poles = Eigen::EigenSolver<Eigen::MatrixXd>(error).eigenvalues().real();
  std::sort(poles.begin(), poles.end());
  testing::ExpectVectorNear(
      poles, Vec({std::exp(-30 * period), std::exp(-20 * period), std::exp(-10 * period)}), 1e-10);
}

TEST(DiscreteEso, GainTendsToTheContinuousGainTimesT) {
  // L_i = g_i T (1 - (3/2) w0 T + ...) for n = 2 (from the closed form): the forward-Euler step
  // of the continuous observer.
  const Eigen::VectorXd gains = BandwidthGains(2, 35);
  for (double period : {1e-4, 1e-5}) {
    SCOPED_TRACE(period);
    const DiscreteEsoMatrices m = DiscreteEso::Discretise(2, 1, gains, period);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(m.l[i] / (gains[i] * period), 1, 2 * 35 * period);
  }
}

DiscreteLesoSettings PaperLeso(double period) {
  DiscreteLesoSettings s;
  s.w0 = 35;
  s.b0 = 1.75512;
  s.period = period;
  return s;
}

TEST(DiscreteLeso, PredictionIsExactOnTheChainOfIntegrators) {
  // y'' = b0 u + d with u held and d constant over a period: from the true state
  // (y, y', d) = (1, 2, -3) the state one period later is (1 + 2 T + (b0 u - 3) T^2 / 2,
  // 2 + (b0 u - 3) T, -3); measured exactly, the estimate lands on it (zero innovation).
  const double period = 1e-3, b0 = 1.75512, u = 4;
  const DiscreteLeso observer(PaperLeso(period));
  const double acceleration = b0 * u - 3;
  const Eigen::Vector3d next(1 + 2 * period + acceleration * period * period / 2,
                             2 + acceleration * period, -3);
  BlockHarness h(observer);
  h.SetChecked(true).SetDiscreteState(Vec({1, 2, -3})).SetInput("u", u).SetInput("y", next[0]);
  testing::ExpectVectorNear(h.DiscreteUpdate(), next, 1e-12);
  EXPECT_EQ(h.OutputValue("xhat"), 1);  // the held estimate, from the state only
  EXPECT_EQ(observer.sample_time().period, period);
}

TEST(DiscreteLeso, InnovationEntersThroughTheGain) {
  // A measurement 0.1 above the prediction moves the estimate by 0.1 L.
  const DiscreteLeso observer(PaperLeso(1e-3));
  BlockHarness h(observer);
  h.SetDiscreteState(Vec({0, 0, 0})).SetInput("u", 0.0).SetInput("y", 0.1);
  testing::ExpectVectorNear(h.DiscreteUpdate(), 0.1 * observer.matrices().l, 1e-15);
}

TEST(DiscreteNleso, WithALinearGIsTheDiscreteLeso) {
  // alpha = 1, K_beta = 0, c_i K_alpha = 1: c_i g(w0 e) / w0 = e.
  DiscreteNlesoSettings s;
  s.w0 = 35;
  s.b0 = 1.75512;
  s.period = 1e-3;
  s.c = {0.5, 0.5, 0.5};
  s.K_alpha = 2;
  s.alpha = 1;
  const DiscreteNleso nonlinear(s);
  const DiscreteLeso linear(PaperLeso(1e-3));
  for (double y : {-0.3, 0.0, 0.02, 1.7}) {
    BlockHarness a(nonlinear), b(linear);
    for (BlockHarness* h : {&a, &b}) {
      h->SetDiscreteState(Vec({0.1, -2, 30})).SetInput("u", 3.0).SetInput("y", y);
    }
    testing::ExpectVectorNear(a.DiscreteUpdate(), b.DiscreteUpdate(), 1e-10);
  }
}

TEST(DiscreteNleso, CorrectionIsTheNlesoInjectionScaledByTheGain) {
  // From xhat = 0 with u = 0 the prediction is 0 and e = y: xhat_i = L_i c_i g(w0 y) / w0 with
  // g(x) = K_alpha |x|^alpha sgn(x) (K_beta = 0); L of the Leso with gains C(3, i) 35^i.
  DiscreteNlesoSettings s;
  s.w0 = 35;
  s.b0 = 1;
  s.period = 1e-3;
  s.c = {0.5, 0.125, 0.0625};
  s.K_alpha = 0.99927;
  s.alpha = 0.301361;
  const DiscreteNleso observer(s);
  const Eigen::VectorXd l = DiscreteEso::Discretise(2, 1, BandwidthGains(2, 35), 1e-3).l;
  const double y = -0.01;
  const double g = -0.99927 * std::pow(35 * 0.01, 0.301361);
  BlockHarness h(observer);
  h.SetDiscreteState(Vec({0, 0, 0})).SetInput("u", 0.0).SetInput("y", y);
  testing::ExpectVectorNear(
      h.DiscreteUpdate(), Vec({l[0] * 0.5 * g / 35, l[1] * 0.125 * g / 35, l[2] * 0.0625 * g / 35}),
      1e-12);
}

TEST(DiscreteSond, OneForwardEulerStepOfTheSondLaw) {
  // z = (0.2, 0.5), r = 1, T = 0.01: z1 = 0.2 + 0.005, z2 = 0.5 + 0.01 a(-0.8, 0.5) with
  // a(e, z2) = -sigma^2 (a tanh(b e / c) + (1 - a) e) - sigma z2.
  DiscreteSondSettings s;
  s.a = 0.97893;
  s.b = 5.58718;
  s.c = 8.38639;
  s.sigma = 26.5;
  s.period = 0.01;
  const DiscreteSond td(s);
  const double acceleration =
      -26.5 * 26.5 * (0.97893 * std::tanh(5.58718 * -0.8 / 8.38639) + (1 - 0.97893) * -0.8) -
      26.5 * 0.5;
  BlockHarness h(td);
  h.SetChecked(true).SetDiscreteState(Vec({0.2, 0.5})).SetInput("r", 1.0);
  testing::ExpectVectorNear(h.DiscreteUpdate(), Vec({0.205, 0.5 + 0.01 * acceleration}), 1e-12);
  EXPECT_EQ(h.OutputValue("z1"), 0.2);
  EXPECT_EQ(h.OutputValue("z2"), 0.5);
}

TEST(DiscreteAdrcBlocks, ErrorsNameTheSampledType) {
  DiscreteNlesoSettings s;
  s.w0 = 0;
  s.beta = {1, 2, 3};
  s.b0 = 1;
  s.c = {1, 1, 1};
  s.K_alpha = 1;
  s.alpha = 0.5;
  testing::ExpectParameterError([&] { DiscreteNleso{s}; }, "w0", "of DiscreteNleso");
  DiscreteLesoSettings leso = PaperLeso(1e-3);
  leso.x0 = {1, 2};
  testing::ExpectParameterError([&] { DiscreteLeso{leso}; }, "x0", "of DiscreteLeso");
}

}  // namespace
}  // namespace blocksim
