#include "blocks/adrc/fal.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "blocks/adrc/fhan.h"

namespace blocksim {
namespace {

TEST(SignedPower, BothSignsAndZero) {
  EXPECT_DOUBLE_EQ(SignedPower(9, 0.5), 3);        // sqrt(9)
  EXPECT_DOUBLE_EQ(SignedPower(-8, 1.0 / 3), -2);  // -cbrt(8)
  EXPECT_EQ(SignedPower(0, 0.3), 0);
  // pow(0, 0) is 1, but sgn(0) = 0 makes the term vanish.
  EXPECT_EQ(SignedPower(0, 0), 0);
  // pow(0, -1) is inf; sgn(0) * inf would be NaN.
  EXPECT_EQ(SignedPower(0, -1), 0);
}

// alpha = 0.5, delta = 0.04: the linear part is e / 0.04^0.5 = 5 e, the power part sqrt|e| sgn e.
TEST(Fal, LinearPartInsideDelta) {
  EXPECT_DOUBLE_EQ(Fal(0.02, 0.5, 0.04), 0.1);
  EXPECT_DOUBLE_EQ(Fal(-0.02, 0.5, 0.04), -0.1);
  EXPECT_EQ(Fal(0, 0.5, 0.04), 0);
}

TEST(Fal, PowerPartOutsideDelta) {
  EXPECT_DOUBLE_EQ(Fal(0.25, 0.5, 0.04), 0.5);
  EXPECT_DOUBLE_EQ(Fal(-0.25, 0.5, 0.04), -0.5);
}

// At |e| = delta both branches give delta^alpha = 0.2: fal is continuous.
TEST(Fal, ContinuousAtDelta) {
  EXPECT_DOUBLE_EQ(Fal(0.04, 0.5, 0.04), 0.2);
  EXPECT_NEAR(Fal(0.04 + 1e-12, 0.5, 0.04), 0.2, 1e-10);
  EXPECT_NEAR(Fal(-0.04 - 1e-12, 0.5, 0.04), -0.2, 1e-10);
}

// delta = 0 leaves no linear part; fal(0) must not be 0 / 0^(1 - alpha) = NaN.
TEST(Fal, ZeroDelta) {
  EXPECT_EQ(Fal(0, 0.5, 0), 0);
  EXPECT_DOUBLE_EQ(Fal(4, 0.5, 0), 2);
  EXPECT_DOUBLE_EQ(Fal(-4, 0.5, 0), -2);
}

// alpha = 1 makes both branches the identity.
TEST(Fal, AlphaOneIsIdentity) {
  EXPECT_DOUBLE_EQ(Fal(3, 1, 0.1), 3);
  EXPECT_DOUBLE_EQ(Fal(0.05, 1, 0.1), 0.05);
  EXPECT_DOUBLE_EQ(Fal(-0.05, 1, 0.1), -0.05);
}

TEST(Fal, OddAndIncreasing) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> e(-3, 3), alpha(0.1, 1.5), delta(0, 0.5);
  for (int k = 0; k < 1000; ++k) {
    const double a = alpha(random), d = delta(random), x = e(random), step = 1e-3;
    EXPECT_DOUBLE_EQ(Fal(-x, a, d), -Fal(x, a, d));
    EXPECT_LT(Fal(x, a, d), Fal(x + step, a, d)) << "x " << x << " alpha " << a << " delta " << d;
  }
}

// r = 2, h = 0.5: d = r h^2 = 0.5.
TEST(Fhan, LinearZoneNearOrigin) {
  // a0 = h x2 = 0.1, y = x1 + a0 = 0.2 (|y| <= d), a = a0 + y = 0.3 (|a| <= d):
  // fhan = -r a / d = -1.2.
  EXPECT_DOUBLE_EQ(Fhan(0.1, 0.2, 2, 0.5), -1.2);
  EXPECT_EQ(Fhan(0, 0, 2, 0.5), 0);
}

TEST(Fhan, SaturatesFarFromOrigin) {
  // x1 = 3, x2 = 0: y = 3 > d, a1 = sqrt(0.5 (0.5 + 24)) = 3.5, a = (3.5 - 0.5) / 2 = 1.5 > d:
  // fhan = -r sgn(a) = -2, and +2 on the other side.
  EXPECT_DOUBLE_EQ(Fhan(3, 0, 2, 0.5), -2);
  EXPECT_DOUBLE_EQ(Fhan(-3, 0, 2, 0.5), 2);
}

TEST(Fhan, LinearZoneAfterTheSwitchingCurve) {
  // x1 = 2.3, x2 = -1.6: a0 = -0.8, y = 1.5 > d, a1 = sqrt(0.5 (0.5 + 12)) = 2.5,
  // a = -0.8 + (2.5 - 0.5) / 2 = 0.2 (|a| <= d): fhan = -2 * 0.2 / 0.5 = -0.8.
  EXPECT_NEAR(Fhan(2.3, -1.6, 2, 0.5), -0.8, 1e-12);
  EXPECT_NEAR(Fhan(-2.3, 1.6, 2, 0.5), 0.8, 1e-12);
}

// The branches meet at |y| = d (y = x1 here, x2 = 0), so fhan has no jump there.
TEST(Fhan, ContinuousAtTheBranchEdge) {
  const double d = 0.5;
  EXPECT_NEAR(Fhan(d - 1e-10, 0, 2, 0.5), Fhan(d + 1e-10, 0, 2, 0.5), 1e-8);
  EXPECT_NEAR(Fhan(-d - 1e-10, 0, 2, 0.5), Fhan(-d + 1e-10, 0, 2, 0.5), 1e-8);
}

}  // namespace
}  // namespace blocksim
