#include "core/study/grid_values.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "core/base/errors.h"
#include "core/study/study_definition.h"

namespace blocksim {
namespace {

TEST(GridValuesTest, LinspaceEndsAreExactAndStepsEqual) {
  // Values that are exact binary fractions: the steps are then exactly equal.
  EXPECT_EQ(Linspace(0, 1, 5), (std::vector<double>{0, 0.25, 0.5, 0.75, 1}));
  EXPECT_EQ(Linspace(-2, 2, 9), (std::vector<double>{-2, -1.5, -1, -0.5, 0, 0.5, 1, 1.5, 2}));
  EXPECT_EQ(Linspace(3, 1, 3), (std::vector<double>{3, 2, 1}));
  EXPECT_EQ(Linspace(0.5, 7, 2), (std::vector<double>{0.5, 7}));
  // Decimal steps come out as the decimals (each the double nearest to it).
  EXPECT_EQ(Linspace(0.5, 1.0, 6), (std::vector<double>{0.5, 0.6, 0.7, 0.8, 0.9, 1.0}));
}

TEST(GridValuesTest, LinspaceInteriorIsWithinAnUlpOfTheExactPoint) {
  const double start = 0.12;
  const double stop = 0.19;
  const std::vector<double> values = Linspace(start, stop, 8);
  EXPECT_EQ(values.front(), start);
  EXPECT_EQ(values.back(), stop);
  for (int i = 0; i < 8; ++i) {
    const long double exact = start + (static_cast<long double>(stop) - start) * i / 7;
    EXPECT_LE(std::abs(values[i] - exact), std::nextafter(values[i], 1.0) - values[i]) << i;
  }
}

TEST(GridValuesTest, LogspaceIsGeometricWithExactEndsAndDecades) {
  EXPECT_EQ(Logspace(1e-3, 1e3, 7), (std::vector<double>{1e-3, 1e-2, 0.1, 1, 10, 100, 1e3}));
  EXPECT_EQ(Logspace(100, 1, 3), (std::vector<double>{100, 10, 1}));
  const std::vector<double> values = Logspace(1, 100, 9);
  ASSERT_EQ(values.size(), 9u);
  EXPECT_EQ(values.front(), 1);
  EXPECT_EQ(values[4], 10);
  EXPECT_EQ(values.back(), 100);
  // The ratio of neighbours is 100^(1/8) = 10^(1/4) throughout.
  for (int i = 0; i + 1 < 9; ++i) {
    EXPECT_DOUBLE_EQ(values[i + 1] / values[i], std::pow(10.0, 0.25)) << i;
  }
  const std::vector<double> odd = Logspace(10, 80, 4);  // ratio 2
  EXPECT_EQ(odd.front(), 10);
  EXPECT_DOUBLE_EQ(odd[1], 20);
  EXPECT_DOUBLE_EQ(odd[2], 40);
  EXPECT_EQ(odd.back(), 80);
}

TEST(GridValuesTest, BadRangesAreRefused) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(CheckLinspace(0, 1, 2), std::nullopt);
  EXPECT_EQ(CheckLinspace(0, 1, 1), "needs a count of at least 2 (both ends), got 1");
  EXPECT_EQ(CheckLinspace(2, 2, 3), "needs two different ends, got 2 twice");
  EXPECT_NE(CheckLinspace(nan, 1, 3)->find("needs finite ends"), std::string::npos);
  EXPECT_EQ(CheckLinspace(0, 1, kMaxRuns + 1),
            "has a count of 1000001, more than the limit of 1000000 runs");
  EXPECT_EQ(CheckLogspace(1, 10, 3), std::nullopt);
  EXPECT_EQ(CheckLogspace(0, 10, 3), "needs positive ends, got 0 and 10");
  EXPECT_EQ(CheckLogspace(-1, -10, 3), "needs positive ends, got -1 and -10");
  EXPECT_EQ(CheckLogspace(1, 10, 0), "needs a count of at least 2 (both ends), got 0");
  EXPECT_THROW(Linspace(0, 1, 1), Error);
  EXPECT_THROW(Logspace(0, 1, 3), Error);
}

}  // namespace
}  // namespace blocksim
