#include "apps/band_series.h"

#include <gtest/gtest.h>

#include <cmath>

namespace blocksim {
namespace {

TEST(BandSeriesTest, StrokesRunUpAndDownBetweenTheCurves) {
  const renderer::Series band = BandSeries({0, 1}, {0, 0}, {1, 2}, "#11223344", "spread");
  EXPECT_EQ(band.color, "#11223344");
  EXPECT_EQ(band.label, "spread");
  // The first point, then kBandStrokes more up to x = 1: two vertices each.
  ASSERT_EQ(band.x.size(), 2u * (kBandStrokes + 1));
  ASSERT_EQ(band.y.size(), band.x.size());
  EXPECT_EQ(band.x[0], 0);
  EXPECT_EQ(band.y[0], 0);
  EXPECT_EQ(band.y[1], 1);
  EXPECT_EQ(band.x[2], band.x[3]);
  EXPECT_EQ(band.y[2], band.y[1] + 1.0 / kBandStrokes);  // downward: from the top
  EXPECT_EQ(band.x.back(), 1);
  for (size_t i = 0; i < band.x.size(); i += 2) {
    EXPECT_EQ(band.x[i], band.x[i + 1]);  // vertical strokes
    const double top = 1 + band.x[i];
    EXPECT_NEAR(std::max(band.y[i], band.y[i + 1]), top, 1e-12);
    EXPECT_EQ(std::min(band.y[i], band.y[i + 1]), 0);
    if (i > 0) {
      EXPECT_LE(band.x[i] - band.x[i - 2], 1.0 / kBandStrokes + 1e-15);
    }
  }
}

TEST(BandSeriesTest, ARepeatedPointIsAStep) {
  // A histogram's two bins: height 1 on [0, 1], 3 on [1, 2].
  const renderer::Series band = BandSeries({0, 1, 1, 2}, {0, 0, 0, 0}, {1, 1, 3, 3}, "#000000", "");
  bool low_step = false;
  bool high_step = false;
  for (size_t i = 0; i < band.x.size(); i += 2) {
    const double top = std::max(band.y[i], band.y[i + 1]);
    if (band.x[i] == 1) (top == 1 ? low_step : high_step) = true;
    EXPECT_EQ(top, band.x[i] < 1 ? 1 : band.x[i] > 1 ? 3 : top);
  }
  EXPECT_TRUE(low_step);
  EXPECT_TRUE(high_step);
}

TEST(BandSeriesTest, NoPointsNoStrokes) {
  EXPECT_TRUE(BandSeries({}, {}, {}, "#000000", "").x.empty());
}

}  // namespace
}  // namespace blocksim
