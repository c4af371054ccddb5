#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "blocks/adrc/han_eso.h"
#include "blocks/adrc/leso.h"
#include "blocks/adrc/nleso.h"
#include "blocks/standard_blocks.h"
#include "core/block_harness.h"
#include "tests/blocks/block_test_util.h"

namespace blocksim {
namespace {

using testing::ExampleWith;
using testing::ExpectParameterError;
using testing::Vec;
using testing::VectorNear;

Eigen::VectorXd Rate(const ExtendedStateObserver& eso, const Eigen::VectorXd& xhat, double y,
                     double u) {
  BlockHarness h(eso);
  h.SetInput("y", y).SetInput("u", u).SetContinuousState(xhat);
  return h.Derivatives();
}

// n = 2, w0 = 10: beta = (3 * 10, 3 * 100, 1000) = (30, 300, 1000); b0 = 2.
TEST(Leso, HandWorkedRates) {
  const Leso eso(LesoSettings{.w0 = 10, .b0 = 2});
  // xhat = (1, 2, 3), y = 1.5 (e = 0.5), u = 0.5:
  //   xhat1' = 2 + 30 * 0.5 = 17, xhat2' = 3 + 2 * 0.5 + 300 * 0.5 = 154, xhat3' = 500.
  EXPECT_TRUE(VectorNear(Rate(eso, Vec({1, 2, 3}), 1.5, 0.5), Vec({17, 154, 500}), 1e-12));
  // e = -0.5: 2 - 15, 3 + 1 - 150, -500.
  EXPECT_TRUE(VectorNear(Rate(eso, Vec({1, 2, 3}), 0.5, 0.5), Vec({-13, -146, -500}), 1e-12));
  // e = 0: only the chain and b0 u.
  EXPECT_TRUE(VectorNear(Rate(eso, Vec({1, 2, 3}), 1, 0.5), Vec({2, 4, 0}), 0));
}

// n = 1: beta = (2 w0, w0^2) = (20, 100), and b0 u enters the first (the n-th) equation.
TEST(Leso, FirstOrder) {
  const Leso eso(LesoSettings{.order = 1, .w0 = 10, .b0 = 2});
  EXPECT_EQ(eso.output_port(0).width, 2);
  EXPECT_TRUE(VectorNear(Rate(eso, Vec({1, 2}), 1.5, 0.5), Vec({2 + 1 + 10, 50}), 1e-12));
}

TEST(Leso, ExplicitGains) {
  const Leso eso(LesoSettings{.beta = {1, 2, 3}, .b0 = 2});
  // e = 0.5: 2 + 0.5, 3 + 1 + 1, 1.5.
  EXPECT_TRUE(VectorNear(Rate(eso, Vec({1, 2, 3}), 1.5, 0.5), Vec({2.5, 5, 1.5}), 1e-15));
}

TEST(Leso, PaperGainsAndInitialEstimate) {
  const Leso eso(LesoSettings{.w0 = 35, .b0 = 1.75, .x0 = {0.5, 0, 0}});
  EXPECT_TRUE(VectorNear(eso.beta(), Vec({105, 3675, 42875}), 1e-9));  // Section 6
  EXPECT_EQ(eso.b0(), 1.75);
  EXPECT_TRUE(VectorNear(eso.continuous_initial_state(), Vec({0.5, 0, 0}), 0));
  EXPECT_TRUE(VectorNear(Leso(LesoSettings{.w0 = 35, .b0 = 1.75}).continuous_initial_state(),
                         Vec({0, 0, 0}), 0));
}

TEST(Leso, EstimateIsTheStateWithoutFeedthrough) {
  const Leso eso(LesoSettings{.w0 = 35, .b0 = 1.75});
  BlockHarness h(eso);
  h.SetContinuousState(Vec({1, -2, 3}));
  EXPECT_TRUE(VectorNear(h.Output("xhat"), Vec({1, -2, 3}), 0));
  EXPECT_FALSE(eso.output_port(0).feedthrough.DependsOn(eso.FindInput("y")));
  EXPECT_FALSE(eso.output_port(0).feedthrough.DependsOn(eso.FindInput("u")));
}

// The error e = x - xhat of a Leso on an exact integrator chain obeys e' = M e, where M is the
// observer's own state matrix (xhat' = M xhat at y = u = 0, read column by column from the
// block). Its characteristic polynomial det(sI - M) must be (s + w0)^(n+1) at every s.
TEST(Leso, ErrorPolesAllAtMinusW0) {
  for (int n = 1; n <= 5; ++n) {
    for (double w0 : {3.0, 35.0}) {
      const Leso eso(LesoSettings{.order = n, .w0 = w0, .b0 = 1.75});
      Eigen::MatrixXd m(n + 1, n + 1);
      for (int j = 0; j <= n; ++j) {
        m.col(j) = Rate(eso, Eigen::VectorXd::Unit(n + 1, j), 0, 0);
      }
      for (double s : {0.0, 1.0, -2.5, 7.0, -w0 + 0.5}) {
        const Eigen::MatrixXd shifted = s * Eigen::MatrixXd::Identity(n + 1, n + 1) - m;
        const double expected = std::pow(s + w0, n + 1);
        EXPECT_NEAR(shifted.determinant(), expected, 1e-10 * std::pow(std::abs(s) + w0, n + 1))
            << "n " << n << " w0 " << w0 << " s " << s;
      }
    }
  }
}

TEST(Leso, ParameterErrors) {
  ExpectParameterError([] { Leso(LesoSettings{.order = 0, .w0 = 35, .b0 = 1}); }, "order",
                       "must be from 1 to 64");
  ExpectParameterError([] { Leso(LesoSettings{.order = 65, .w0 = 35, .b0 = 1}); }, "order");
  ExpectParameterError([] { Leso(LesoSettings{.w0 = 0, .b0 = 1}); }, "w0",
                       "must be positive when beta is empty");
  ExpectParameterError([] { Leso(LesoSettings{.w0 = -1, .b0 = 1}); }, "w0", "must be non-negative");
  ExpectParameterError([] { Leso(LesoSettings{.beta = {1, 2}, .b0 = 1}); }, "beta");
  ExpectParameterError(
      [] {
        Leso(LesoSettings{.beta = {1, -2, 3}, .b0 = 1});
      },
      "beta", "must be positive and finite in every element");
  ExpectParameterError([] { Leso(LesoSettings{.w0 = 35, .b0 = INFINITY}); }, "b0",
                       "must be finite");
  ExpectParameterError([] { Leso(LesoSettings{.w0 = 35, .b0 = 1, .x0 = {0.5}}); }, "x0");
  ExpectParameterError([] { StandardBlocks().Make("Leso", ExampleWith("Leso", "order", 1.5)); },
                       "order", "whole number");
}

// b0 is the plant's: an observer without it is an error naming b0 and the type, on both paths.
TEST(Leso, B0IsRequired) {
  ExpectParameterError([] { Leso(LesoSettings{.w0 = 35}); }, "b0", "of Leso is required");
  ExpectParameterError(
      [] {
        StandardBlocks().Make("Leso", {{"w0", 35.0}});
      },
      "b0", "Leso needs parameter 'b0'");
}

// n = 2, w0 = 2: beta = (3, 3 * 2, 4) = (3, 6, 4); c = (1, 0.5, 0.25); K_alpha = 2,
// alpha = 0.5, K_beta = 0.5, beta_exponent = 1; b0 = 2.
NlesoSettings HandNleso() {
  NlesoSettings s;
  s.w0 = 2;
  s.b0 = 2;
  s.c = {1, 0.5, 0.25};
  s.K_alpha = 2;
  s.alpha = 0.5;
  s.K_beta = 0.5;
  s.beta_exponent = 1;
  return s;
}

TEST(Nleso, HandWorkedRates) {
  const Nleso eso(HandNleso());
  EXPECT_TRUE(VectorNear(eso.beta(), Vec({3, 6, 4}), 1e-15));
  // xhat = (1, 2, 3), y = 3: e = 2, w0 e = 4, G = 2 sqrt(4) + 0.5 * 4 * 4 = 12.
  //   xhat1' = 2 + 3 * 1 * 12 = 38, xhat2' = 3 + 2 * 0.5 + 6 * 0.5 * 12 = 40,
  //   xhat3' = 4 * 0.25 * 12 = 12.
  EXPECT_TRUE(VectorNear(Rate(eso, Vec({1, 2, 3}), 3, 0.5), Vec({38, 40, 12}), 1e-12));
  // y = -1: e = -2, G = -12.
  EXPECT_TRUE(VectorNear(Rate(eso, Vec({1, 2, 3}), -1, 0.5), Vec({-34, -32, -12}), 1e-12));
  // y = 1: e = 0, G = 0.
  EXPECT_TRUE(VectorNear(Rate(eso, Vec({1, 2, 3}), 1, 0.5), Vec({2, 4, 0}), 0));
}

// The paper's NLESO (Section 6), as models/eadrc_nleso.xml sets it.
NlesoSettings PaperNleso() {
  NlesoSettings s;
  s.w0 = 35;
  s.b0 = 1.75512;
  s.c = {0.5, 0.125, 0.0625};
  s.K_alpha = 0.99927;
  s.alpha = 0.301361;
  s.K_beta = 0.38;
  s.beta_exponent = 0.305151;
  return s;
}

TEST(Nleso, PaperGains) {
  const Nleso eso(PaperNleso());
  EXPECT_TRUE(VectorNear(eso.beta(), Vec({3, 105, 1225}), 1e-9));  // Section 6
}

// g is odd, g(0) = 0, and continuous at 0 despite the infinite slope of |x|^alpha sgn(x).
TEST(Nleso, GIsOddAndVanishesAtZero) {
  const Nleso eso(PaperNleso());
  EXPECT_EQ(eso.G(0), 0);
  std::mt19937 random(11);
  std::uniform_real_distribution<double> x(-100, 100);
  for (int k = 0; k < 1000; ++k) {
    const double v = x(random);
    EXPECT_DOUBLE_EQ(eso.G(-v), -eso.G(v));
    EXPECT_EQ(eso.G(v) > 0, v > 0);
  }
  EXPECT_LT(std::abs(eso.G(1e-15)), 1e-4);  // K_alpha (1e-15)^0.301361 = 3e-5
  // Through the block: xhat' at xhat = 0, u = 0 is beta_i c_i g(w0 y), odd in y.
  EXPECT_TRUE(
      VectorNear(Rate(eso, Vec({0, 0, 0}), -0.3, 0), -Rate(eso, Vec({0, 0, 0}), 0.3, 0), 1e-12));
}

// alpha = 1, K_beta = 0, c_i K_alpha = 1: beta_i g_i(w0 e) = C(n+1, i) w0^(i-1) w0 e, the Leso
// injection with its bandwidth gains C(n+1, i) w0^i.
TEST(Nleso, ReducesToLeso) {
  for (int n : {1, 2, 3}) {
    NlesoSettings s;
    s.order = n;
    s.w0 = 7;
    s.b0 = 1.3;
    s.K_alpha = 2;
    s.c.assign(n + 1, 0.5);
    s.alpha = 1;
    s.K_beta = 0;
    const Nleso nonlinear(s);
    const Leso linear(LesoSettings{.order = n, .w0 = 7, .b0 = 1.3});
    std::mt19937 random(n);
    std::uniform_real_distribution<double> value(-2, 2);
    for (int k = 0; k < 100; ++k) {
      Eigen::VectorXd xhat(n + 1);
      for (int i = 0; i <= n; ++i) xhat[i] = value(random);
      const double y = value(random), u = value(random);
      const Eigen::VectorXd expected = Rate(linear, xhat, y, u);
      EXPECT_TRUE(VectorNear(Rate(nonlinear, xhat, y, u), expected,
                             1e-12 * (1 + expected.cwiseAbs().maxCoeff())));
    }
  }
}

TEST(Nleso, ParameterErrors) {
  NlesoSettings three_weights = PaperNleso();
  three_weights.order = 3;  // c keeps the paper's 3 weights, but order 3 needs 4
  ExpectParameterError([&] { Nleso{three_weights}; }, "c", "needs 4 values");
  NlesoSettings zero_alpha = PaperNleso();
  zero_alpha.alpha = 0;
  ExpectParameterError([&] { Nleso{zero_alpha}; }, "alpha", "must be positive");
  NlesoSettings negative_weight = PaperNleso();
  negative_weight.c = {0.5, -0.125, 0.0625};
  ExpectParameterError([&] { Nleso{negative_weight}; }, "c");
  ExpectParameterError([] { StandardBlocks().Make("Nleso", ExampleWith("Nleso", "K_beta", -1.0)); },
                       "K_beta", "must be non-negative");
  Parameters explicit_gains = ExampleWith("Nleso", "w0", 0.0);
  explicit_gains.Set("beta", std::vector<double>{1, 2, 3});
  ExpectParameterError([&] { StandardBlocks().Make("Nleso", explicit_gains); }, "w0");
}

// The shape of g (c, K_alpha, alpha) has no neutral value.
TEST(Nleso, ShapeOfGIsRequired) {
  NlesoSettings no_weights = PaperNleso();
  no_weights.c = {};
  ExpectParameterError([&] { Nleso{no_weights}; }, "c", "of Nleso is required");
  NlesoSettings no_alpha = PaperNleso();
  no_alpha.alpha = NAN;
  ExpectParameterError([&] { Nleso{no_alpha}; }, "alpha", "of Nleso is required");
}

// beta = (1, 2, 4), alpha = (1, 0.5, 0.25) (Han's, when none is given), delta = 1/16, b0 = 2.
TEST(HanEso, HandWorkedRates) {
  HanEsoSettings s;
  s.beta = {1, 2, 4};
  s.b0 = 2;
  s.delta = 1.0 / 16;
  const HanEso eso(s);
  // xhat = (1, 2, 3), y = 17: e = 16, fal = (16, 4, 2):
  //   xhat1' = 2 + 16, xhat2' = 3 + 1 + 2 * 4 = 12, xhat3' = 4 * 2 = 8.
  EXPECT_TRUE(VectorNear(Rate(eso, Vec({1, 2, 3}), 17, 0.5), Vec({18, 12, 8}), 1e-12));
  // e = 1/32 inside delta: fal = e / delta^(1 - alpha) = (1/32, 1/32 * 4, 1/32 * 8):
  //   xhat1' = 2 + 1/32, xhat2' = 4 + 2/8, xhat3' = 4/4.
  EXPECT_TRUE(VectorNear(Rate(eso, Vec({1, 2, 3}), 1 + 1.0 / 32, 0.5), Vec({2 + 1.0 / 32, 4.25, 1}),
                         1e-12));
  // e = -16.
  EXPECT_TRUE(VectorNear(Rate(eso, Vec({1, 2, 3}), -15, 0.5), Vec({-14, -4, -8}), 1e-12));
}

// w0 = 35, b0 = 1.75, delta = 0.01: a HanEso that builds.
HanEsoSettings WorkingHanEso() {
  HanEsoSettings s;
  s.w0 = 35;
  s.b0 = 1.75;
  s.delta = 0.01;
  return s;
}

TEST(HanEso, ParameterErrors) {
  HanEsoSettings short_alpha = WorkingHanEso();
  short_alpha.alpha = {1, 0.5};
  ExpectParameterError([&] { HanEso{short_alpha}; }, "alpha", "needs 3 values");
  HanEsoSettings zero_alpha = WorkingHanEso();
  zero_alpha.alpha = {1, 0, 0.25};
  ExpectParameterError([&] { HanEso{zero_alpha}; }, "alpha", "must be positive");
  HanEsoSettings negative_delta = WorkingHanEso();
  negative_delta.delta = -0.1;
  ExpectParameterError([&] { HanEso{negative_delta}; }, "delta", "must be non-negative");
  HanEsoSettings no_delta = WorkingHanEso();
  no_delta.delta = NAN;
  ExpectParameterError([&] { HanEso{no_delta}; }, "delta", "of HanEso is required");
}

}  // namespace
}  // namespace blocksim
