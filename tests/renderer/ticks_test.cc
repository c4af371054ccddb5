#include "renderer/ticks.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace blocksim::renderer {
namespace {

using Labels = std::vector<std::string>;

// Every step is m * 10^k with m in {1, 2, 2.5, 5}.
bool IsNiceStep(double step) {
  const double scaled = step / std::pow(10.0, std::floor(std::log10(step)));
  for (double m : {1.0, 2.0, 2.5, 5.0}) {
    if (std::abs(scaled - m) < 1e-9) return true;
  }
  return false;
}

TEST(TicksTest, ZeroToTen) {
  // raw step 10 / 5 = 2, itself nice.
  const TickSet ticks = ComputeTicks(0, 10, 5);
  EXPECT_EQ(ticks.values, (std::vector<double>{0, 2, 4, 6, 8, 10}));
  EXPECT_EQ(ticks.labels, (Labels{"0", "2", "4", "6", "8", "10"}));
  EXPECT_TRUE(ticks.multiplier.empty());
}

TEST(TicksTest, StepOfTwoAndAHalfGetsOneDecimal) {
  // raw step 10 / 4 = 2.5.
  EXPECT_EQ(ComputeTicks(0, 10, 4).labels, (Labels{"0.0", "2.5", "5.0", "7.5", "10.0"}));
}

TEST(TicksTest, PeakRangeUsesTypographicMinus) {
  // raw step 147.4 / 6 = 24.57 -> 25; multiples of 25 in [-139.6, 7.8] run from -125 to 0.
  const TickSet ticks = ComputeTicks(-139.6, 7.8, 6);
  EXPECT_EQ(ticks.values, (std::vector<double>{-125, -100, -75, -50, -25, 0}));
  EXPECT_EQ(ticks.labels,
            (Labels{"\u2212125", "\u2212100", "\u221275", "\u221250", "\u221225", "0"}));
}

TEST(TicksTest, NarrowRangeNearOne) {
  // raw step 0.0009 / 5 = 1.8e-4 -> 2e-4; k = ceil(4997.5) .. floor(5002).
  const TickSet ticks = ComputeTicks(0.9995, 1.0004, 5);
  EXPECT_EQ(ticks.labels, (Labels{"0.9996", "0.9998", "1.0000", "1.0002", "1.0004"}));
  EXPECT_TRUE(ticks.multiplier.empty());
}

TEST(TicksTest, MicroRangeGetsAMultiplier) {
  // raw step 5e-7, nice already; labels in units of 1e-6 need one decimal.
  const TickSet ticks = ComputeTicks(1e-6, 3e-6, 4);
  EXPECT_EQ(ticks.labels, (Labels{"1.0", "1.5", "2.0", "2.5", "3.0"}));
  EXPECT_EQ(ticks.multiplier, "×10⁻⁶");
  EXPECT_EQ(ticks.values.front(), 1e-6);
  EXPECT_EQ(ticks.values.back(), 3e-6);
}

TEST(TicksTest, LargeValuesGetAPositiveMultiplier) {
  const TickSet ticks = ComputeTicks(0, 2e5, 4);  // step 5e4
  EXPECT_EQ(ticks.multiplier, "×10⁵");
  EXPECT_EQ(ticks.labels, (Labels{"0.0", "0.5", "1.0", "1.5", "2.0"}));
}

TEST(TicksTest, NoFloatNoise) {
  // 3 * 0.1 is 0.30000000000000004 in doubles; the tick must be the double nearest 0.3.
  const TickSet ticks = ComputeTicks(0, 0.3, 3);
  ASSERT_EQ(ticks.values.size(), 4u);
  EXPECT_EQ(ticks.values[3], 0.3);
  EXPECT_EQ(ticks.labels, (Labels{"0.0", "0.1", "0.2", "0.3"}));
  for (const std::string& label : ComputeTicks(-0.7, 0.7, 7).labels) {
    EXPECT_LE(label.size(), 6u) << label;  // "−0.6" is 6 bytes in UTF-8
    EXPECT_EQ(label.find("000"), std::string::npos) << label;
  }
}

TEST(TicksTest, ZeroIsNeverNegative) {
  for (const std::string& label : ComputeTicks(-1, 1, 4).labels) {
    EXPECT_NE(label, "\u22120.0");
    EXPECT_NE(label, "-0.0");
  }
}

TEST(TicksTest, PropertiesHoldOverManyRanges) {
  for (double lo : {-1e7, -3.3, 0.0, 0.01, 123.456}) {
    for (double span : {1e-5, 0.37, 1.0, 42.0, 9e6}) {
      for (int intervals = 1; intervals <= 9; ++intervals) {
        const TickSet ticks = ComputeTicks(lo, lo + span, intervals);
        // A billionth of a step (ticks that far out still count), or the rounding of lo + span.
        const double tolerance = std::max(2e-9 * ticks.step, 1e-9 * std::abs(lo));
        EXPECT_TRUE(IsNiceStep(ticks.step)) << ticks.step;
        EXPECT_LE(ticks.values.size(), static_cast<std::size_t>(intervals) + 1);
        EXPECT_EQ(ticks.values.size(), ticks.labels.size());
        for (std::size_t i = 0; i < ticks.values.size(); ++i) {
          EXPECT_GE(ticks.values[i], lo - tolerance);
          EXPECT_LE(ticks.values[i], lo + span + tolerance);
          if (i > 0) {
            EXPECT_NE(ticks.labels[i], ticks.labels[i - 1]);
          }
        }
      }
    }
  }
}

// Limits a figure may give (the loader accepts any finite pair) but whose span or step doubles
// cannot hold: -1e308 1e308 once made the step infinite and cast log10(inf) to int.
TEST(TicksTest, RangesAtTheEndsOfTheDoublesGetFiniteTicks) {
  struct Case {
    double lo, hi;
    int intervals;
  };
  for (const Case& c : {Case{-1e308, 1e308, 9}, Case{-1e308, 1e308, 1},
                        Case{-1.7976931348623157e308, 1.7976931348623157e308, 4},
                        Case{0, 5e-324, 5}, Case{-1e-310, 1e-310, 1}, Case{1e-310, 2e-310, 9}}) {
    SCOPED_TRACE(testing::Message() << c.lo << " " << c.hi << " " << c.intervals);
    const TickSet ticks = ComputeTicks(c.lo, c.hi, c.intervals);
    EXPECT_TRUE(std::isfinite(ticks.step) && ticks.step > 0) << ticks.step;
    ASSERT_EQ(ticks.values.size(), ticks.labels.size());
    for (std::size_t i = 0; i < ticks.values.size(); ++i) {
      EXPECT_TRUE(std::isfinite(ticks.values[i]));
      EXPECT_GE(ticks.values[i], c.lo);
      EXPECT_LE(ticks.values[i], c.hi);
      EXPECT_LE(ticks.labels[i].size(), 24u) << ticks.labels[i];
    }
  }
  // Halving the limits before subtracting keeps the usual step choice: 2e308 / 9 -> 2.5e307.
  const TickSet wide = ComputeTicks(-1e308, 1e308, 9);
  EXPECT_EQ(wide.step, 2.5e307);
  EXPECT_EQ(wide.values.front(), -1e308);
  EXPECT_EQ(wide.values.back(), 1e308);
  EXPECT_EQ(wide.multiplier, "×10³⁰⁸");
  // One interval cannot span 2e308: the largest step, 1e308, gives three ticks.
  EXPECT_EQ(ComputeTicks(-1e308, 1e308, 1).values, (std::vector<double>{-1e308, 0, 1e308}));
}

TEST(TicksTest, LoneZeroTickHasAShortLabel) {
  // The step 2e-62 puts only 0 inside the range; its label once carried 62 decimals, more than
  // the label buffer holds.
  const TickSet ticks = ComputeTicks(-1e-62, 1e-62, 1);
  EXPECT_EQ(ticks.values, (std::vector<double>{0}));
  EXPECT_EQ(ticks.labels, (Labels{"0"}));
  EXPECT_EQ(ticks.multiplier, "×10⁻⁶²");
}

TEST(TicksTest, RejectsEmptyRange) {
  EXPECT_THROW(ComputeTicks(1, 1, 5), std::invalid_argument);
  EXPECT_THROW(ComputeTicks(0, NAN, 5), std::invalid_argument);
}

TEST(TicksTest, IntervalsFollowTheAxisLength) {
  EXPECT_EQ(MaxTickIntervals(480, 48), 9);  // ten would fit; matplotlib stops at nine
  EXPECT_EQ(MaxTickIntervals(200, 48), 4);
  EXPECT_EQ(MaxTickIntervals(10, 48), 1);
}

}  // namespace
}  // namespace blocksim::renderer
