#include "core/study/standard_normal.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace blocksim {
namespace {

TEST(StandardNormalTest, QuantileMatchesCPythonBitForBit) {
  // statistics.NormalDist().inv_cdf(p) of CPython 3.11, an independent implementation of AS 241
  // in the same order of operations, across all three branches.
  const struct {
    double p;
    double z;
  } cases[] = {
      {1e-300, -37.047096299361201},
      {1e-20, -9.2623400897984052},
      {1e-10, -6.3613409024040557},
      {1e-05, -4.2648907939228256},
      {0.001, -3.0902323061678132},
      {0.02425, -1.9729610513118845},
      {0.075, -1.4395314709384557},
      {0.3, -0.52440051270804067},
      {0.5, 0},
      {0.6, 0.25334710313579978},
      {0.924, 1.4325027208258119},
      {0.975, 1.9599639845400536},
      {0.99999, 4.2648907939238399},
      {1 - 0x1p-53, 8.2095361516013856},
  };
  for (const auto& c : cases) EXPECT_EQ(NormalQuantile(c.p), c.z) << c.p;
}

TEST(StandardNormalTest, KnownValues) {
  EXPECT_EQ(NormalCdf(0), 0.5);
  EXPECT_NEAR(NormalQuantile(0.975), 1.959963984540054, 1e-15);  // the two-sided 95% point
  EXPECT_NEAR(NormalCdf(1.959963984540054), 0.975, 1e-16);
  EXPECT_NEAR(NormalCdf(-1), 0.15865525393145707, 1e-17);
  EXPECT_EQ(NormalQuantile(0), -std::numeric_limits<double>::infinity());
  EXPECT_EQ(NormalQuantile(1), std::numeric_limits<double>::infinity());
}

TEST(StandardNormalTest, QuantileInvertsTheCdfIntoTheFarTails) {
  // In the lower tail Phi(z) has relative sensitivity phi(z) / Phi(z) ~ |z| to z, so a relative
  // error e in z moves Phi by about z^2 e; so does a relative error e in erfc's argument
  // z / sqrt(2), since erfc(x) ~ exp(-x^2). A few ulps of each give the bound
  // 8 (z^2 + 1) 2^-53: 1.2e-12 at z = -37, 8.9e-16 near the middle.
  for (double p = 1e-300; p < 0.5; p *= 3.7) {
    const double z = NormalQuantile(p);
    EXPECT_NEAR(NormalCdf(z) / p, 1, 8 * (z * z + 1) * 0x1p-53) << p;
  }
}

TEST(StandardNormalTest, QuantileIsOddAboutOneHalf) {
  // Dyadic p, for which 1 - p is exact: both branches are then mirror images.
  for (int k = 1; k < 512; ++k) {
    const double p = k / 1024.0;
    EXPECT_EQ(NormalQuantile(1 - p), -NormalQuantile(p)) << p;
  }
  EXPECT_EQ(NormalQuantile(1 - 0x1p-30), -NormalQuantile(0x1p-30));
}

}  // namespace
}  // namespace blocksim
