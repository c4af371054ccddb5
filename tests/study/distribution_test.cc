#include "core/study/distribution.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "core/study/standard_normal.h"

namespace blocksim {
namespace {

constexpr double kLowestUnit = 0x1p-53;  // the extremes UnitInterval returns
constexpr double kHighestUnit = 1 - 0x1p-53;

TEST(DistributionTest, QuantilesOfTheUntruncatedDistributions) {
  EXPECT_EQ(Quantile(UniformDistribution{0, 4}, 0.25), 1);
  EXPECT_EQ(Quantile(UniformDistribution{-1, 1}, 0.5), 0);
  EXPECT_EQ(Quantile(NormalDistribution{2, 3, {}}, 0.5), 2);
  EXPECT_EQ(Quantile(NormalDistribution{2, 3, {}}, 0.975), 2 + 3 * NormalQuantile(0.975));
  EXPECT_EQ(Quantile(LogNormalDistribution{-0.94, 0.1, {}}, 0.3),
            std::exp(-0.94 + 0.1 * NormalQuantile(0.3)));
  EXPECT_EQ(Quantile(LogNormalDistribution{-0.94, 0.1, {}}, 0.5), std::exp(-0.94));  // median
}

TEST(DistributionTest, UniformStaysInsideItsRangeAtTheExtremes) {
  const UniformDistribution uniform{0.12, 0.19};
  EXPECT_GE(Quantile(uniform, kLowestUnit), 0.12);
  EXPECT_LE(Quantile(uniform, kHighestUnit), 0.19);
}

// The CDF of a truncated normal at x, from the upper tail Q(x) = erfc(x / sqrt 2) / 2 (which
// keeps its precision where Phi is close to 1).
double TruncatedCdf(double x, double a, double b) {
  const auto q = [](double z) { return 0.5 * std::erfc(z / std::sqrt(2.0)); };
  return (q(a) - q(x)) / (q(a) - q(b));
}

TEST(DistributionTest, TruncatedNormalIsTheInverseOfItsCdf) {
  // Below the mean, across it, and entirely above it (the mirrored path).
  for (const Interval interval :
       {Interval{-3, -1}, Interval{-1, 2}, Interval{1, 3}, Interval{4, 4.5}}) {
    const NormalDistribution normal{0, 1, interval};
    double previous = -std::numeric_limits<double>::infinity();
    for (double u = 0.01; u < 1; u += 0.01) {
      const double x = Quantile(normal, u);
      EXPECT_GT(x, previous) << "not increasing at u " << u;
      EXPECT_NEAR(TruncatedCdf(x, interval.low, interval.high), u, 1e-9)
          << interval.low << " " << interval.high << " u " << u;
      previous = x;
    }
    EXPECT_GE(Quantile(normal, kLowestUnit), interval.low);
    EXPECT_LE(Quantile(normal, kHighestUnit), interval.high);
    EXPECT_NEAR(Quantile(normal, kLowestUnit), interval.low, 1e-6);
    EXPECT_NEAR(Quantile(normal, kHighestUnit), interval.high, 1e-6);
  }
  // A symmetric interval has the mean as its median.
  EXPECT_NEAR(Quantile(NormalDistribution{5, 2, Interval{3, 7}}, 0.5), 5, 1e-15);
}

TEST(DistributionTest, TruncatedLogNormalTruncatesTheValueNotItsLog) {
  const LogNormalDistribution lognormal{-0.7, 0.3, Interval{0.1, 0.9}};
  for (double u = 0.05; u < 1; u += 0.05) {
    const double x = Quantile(lognormal, u);
    EXPECT_NEAR(TruncatedCdf((std::log(x) + 0.7) / 0.3, (std::log(0.1) + 0.7) / 0.3,
                             (std::log(0.9) + 0.7) / 0.3),
                u, 1e-12);
  }
  EXPECT_GE(Quantile(lognormal, kLowestUnit), 0.1);
  EXPECT_LE(Quantile(lognormal, kHighestUnit), 0.9);
}

testing::AssertionResult HasProblem(const Distribution& distribution, const std::string& field,
                                    const std::string& fragment) {
  const std::optional<FieldProblem> problem = CheckDistribution(distribution);
  if (!problem) return testing::AssertionFailure() << "no problem";
  if (problem->field != field || problem->message.find(fragment) == std::string::npos) {
    return testing::AssertionFailure() << problem->field << ": " << problem->message;
  }
  return testing::AssertionSuccess();
}

TEST(DistributionTest, ChecksNameTheFieldAtFault) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(CheckDistribution(UniformDistribution{0.12, 0.19}), std::nullopt);
  EXPECT_TRUE(
      HasProblem(UniformDistribution{0.19, 0.12}, "uniform", "needs low < high, got 0.19 0.12"));
  EXPECT_TRUE(HasProblem(UniformDistribution{0, inf}, "uniform", "needs finite numbers"));
  EXPECT_TRUE(HasProblem(NormalDistribution{0.2752, -0.02, {}}, "normal",
                         "needs a positive standard deviation, got -0.02"));
  EXPECT_TRUE(
      HasProblem(NormalDistribution{0.2752, 0, {}}, "normal", "positive standard deviation"));
  EXPECT_TRUE(
      HasProblem(LogNormalDistribution{-0.94, 0, {}}, "lognormal", "needs a positive sigma"));
  EXPECT_TRUE(HasProblem(NormalDistribution{1.1882, 0.05, Interval{1.4, 1.0}}, "truncate",
                         "needs low < high, got 1.4 1"));
  EXPECT_TRUE(HasProblem(LogNormalDistribution{0, 1, Interval{0, 2}}, "truncate",
                         "of a lognormal needs a positive low end"));
}

TEST(DistributionTest, TruncationToANegligibleIntervalIsRefused) {
  // [0.4, 0.5] lies 6.2 to 11 standard deviations above the mean 0.2752: P = 2.2e-10.
  EXPECT_TRUE(HasProblem(NormalDistribution{0.2752, 0.02, Interval{0.4, 0.5}}, "truncate",
                         "holds a probability of 2.2e-10 under normal 0.2752 0.02, less than "
                         "1e-06"));
  // The mirror image below the mean, and a lognormal's.
  EXPECT_TRUE(
      HasProblem(NormalDistribution{0, 1, Interval{-9, -8}}, "truncate", "less than 1e-06"));
  EXPECT_TRUE(
      HasProblem(LogNormalDistribution{0, 0.1, Interval{3, 4}}, "truncate", "less than 1e-06"));
  // Narrow but central intervals are kept: +-0.01 sd holds 0.008.
  EXPECT_EQ(CheckDistribution(NormalDistribution{0, 1, Interval{-0.01, 0.01}}), std::nullopt);
  // 4.5 sd out still holds 3.4e-6.
  EXPECT_EQ(CheckDistribution(NormalDistribution{0, 1, Interval{4.5, 10}}), std::nullopt);
}

TEST(DistributionTest, NamesAreTheAttributesOfTheFormat) {
  EXPECT_EQ(DistributionName(UniformDistribution{}), "uniform");
  EXPECT_EQ(DistributionName(NormalDistribution{}), "normal");
  EXPECT_EQ(DistributionName(LogNormalDistribution{}), "lognormal");
}

}  // namespace
}  // namespace blocksim
