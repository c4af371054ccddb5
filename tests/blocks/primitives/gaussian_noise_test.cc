#include "blocks/sources/gaussian_noise.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "blocks/standard_blocks.h"
#include "core/block_harness.h"
#include "tests/blocks/block_test_util.h"

namespace blocksim {
namespace {

using testing::ExpectParameterError;

// The first `n` held values, taking the block through n sample hits as the engine does: the
// discrete update's result becomes the state, and the output reads it.
std::vector<double> Draws(const GaussianNoise& block, int n) {
  BlockHarness h(block);
  std::vector<double> values;
  for (int k = 0; k < n; ++k) {
    h.SetDiscreteState(h.DiscreteUpdate());
    values.push_back(h.OutputValue(0));
  }
  return values;
}

double Mean(const std::vector<double>& v) {
  double sum = 0;
  for (double x : v) sum += x;
  return sum / static_cast<double>(v.size());
}

double SampleVariance(const std::vector<double>& v) {
  const double mean = Mean(v);
  double sum = 0;
  for (double x : v) sum += (x - mean) * (x - mean);
  return sum / static_cast<double>(v.size() - 1);
}

// Pearson correlation of a[i] and b[i].
double Correlation(const std::vector<double>& a, const std::vector<double>& b) {
  const double ma = Mean(a);
  const double mb = Mean(b);
  double ab = 0, aa = 0, bb = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    ab += (a[i] - ma) * (b[i] - mb);
    aa += (a[i] - ma) * (a[i] - ma);
    bb += (b[i] - mb) * (b[i] - mb);
  }
  return ab / std::sqrt(aa * bb);
}

TEST(GaussianNoise, IsASampledBlockHoldingValueAndCount) {
  const GaussianNoise noise(GaussianNoiseSettings{
      .mean = 0.5, .variance = 4, .seed = 7, .period = 0.01, .offset = 0.002});
  EXPECT_EQ(noise.num_inputs(), 0);
  EXPECT_FALSE(noise.output_port(0).feedthrough.all());
  EXPECT_EQ(noise.sample_time().period, 0.01);
  EXPECT_EQ(noise.sample_time().offset, 0.002);
  ASSERT_EQ(noise.discrete_state_size(), 2);
  // Before the first hit the output is the mean, and no draw has been made.
  EXPECT_EQ(BlockHarness(noise).OutputValue(0), 0.5);
  EXPECT_EQ(noise.discrete_initial_state()[1], 0);
}

TEST(GaussianNoise, EachDrawIsAFunctionOfSeedAndIndexOnly) {
  const GaussianNoise noise(
      GaussianNoiseSettings{.mean = 0.5, .variance = 4, .seed = 7, .period = 0.01});
  const std::vector<double> sequence = Draws(noise, 6);
  // Updating from the state after five hits, whatever value it holds, gives the sixth draw, and
  // asking twice gives the same answer: the block keeps no generator state of its own.
  BlockHarness h(noise);
  h.SetDiscreteState(testing::Vec({123.0, 5}));
  const Eigen::VectorXd first = h.DiscreteUpdate();
  const Eigen::VectorXd second = h.DiscreteUpdate();
  EXPECT_EQ(first[0], sequence[5]);
  EXPECT_EQ(first[1], 6);
  EXPECT_EQ(second, first);
  // The value is mean + sqrt(variance) * z_k.
  EXPECT_DOUBLE_EQ(first[0], 0.5 + 2 * GaussianNoise::StandardNormal(7, 5));
}

TEST(GaussianNoise, SameSeedSameSequenceOtherSeedOtherSequence) {
  const std::vector<double> a = Draws(GaussianNoise(GaussianNoiseSettings{.seed = 42}), 200);
  const std::vector<double> b = Draws(GaussianNoise(GaussianNoiseSettings{.seed = 42}), 200);
  const std::vector<double> c = Draws(GaussianNoise(GaussianNoiseSettings{.seed = 43}), 200);
  EXPECT_EQ(a, b);
  int equal = 0;
  for (size_t i = 0; i < a.size(); ++i) equal += a[i] == c[i];
  EXPECT_EQ(equal, 0);
}

// N = 20000 draws with mean m = 0.5 and variance s^2 = 4 (standard deviation 2). For a correct
// generator of independent N(m, s^2) values:
//  - the sample mean is N(m, s^2 / N); |mean - m| > 5 s / sqrt(N) = 0.0707 has probability
//    2 * Phi(-5) = 5.7e-7;
//  - (N - 1) S^2 / s^2 is chi-square with N - 1 degrees of freedom, so S^2 has standard deviation
//    s^2 sqrt(2 / (N - 1)) = 0.0400; by the Wilson-Hilferty approximation (which accounts for the
//    chi-square's skew) |S^2 - s^2| > 5.5 of those (0.220) has probability about 5e-8;
//  - the sample correlation of independent sequences is approximately N(0, 1 / N);
//    |r| > 5.5 / sqrt(N) = 0.0389 has probability 2 * Phi(-5.5) = 3.8e-8 for each of the two
//    correlations checked below.
// Together a correct generator fails this test with probability below 1e-6.
TEST(GaussianNoise, MomentsAndIndependenceOfTwentyThousandDraws) {
  constexpr int kN = 20000;
  const double sigma = 2;
  const std::vector<double> x =
      Draws(GaussianNoise(GaussianNoiseSettings{
                .mean = 0.5, .variance = sigma * sigma, .seed = 1, .period = 0.001}),
            kN);
  EXPECT_NEAR(Mean(x), 0.5, 5 * sigma / std::sqrt(kN));
  EXPECT_NEAR(SampleVariance(x), sigma * sigma, 5.5 * sigma * sigma * std::sqrt(2.0 / (kN - 1)));

  // Consecutive draws of one seed, and the same indices of neighbouring seeds, are uncorrelated.
  const std::vector<double> head(x.begin(), x.end() - 1);
  const std::vector<double> tail(x.begin() + 1, x.end());
  EXPECT_NEAR(Correlation(head, tail), 0, 5.5 / std::sqrt(kN - 1));
  const std::vector<double> y =
      Draws(GaussianNoise(GaussianNoiseSettings{
                .mean = 0.5, .variance = sigma * sigma, .seed = 2, .period = 0.001}),
            kN);
  EXPECT_NEAR(Correlation(x, y), 0, 5.5 / std::sqrt(kN));
}

TEST(GaussianNoise, ZeroVarianceGivesTheMean) {
  for (double value :
       Draws(GaussianNoise(GaussianNoiseSettings{.mean = -3, .variance = 0, .seed = 5}), 10))
    EXPECT_EQ(value, -3);
}

TEST(GaussianNoise, FromParameters) {
  const auto noise = StandardBlocks().Make(
      "GaussianNoise",
      {{"mean", 1.0}, {"variance", 0.25}, {"seed", 9.0}, {"period", 0.5}, {"offset", 0.0}});
  EXPECT_EQ(noise->sample_time().period, 0.5);
  EXPECT_DOUBLE_EQ(Draws(dynamic_cast<const GaussianNoise&>(*noise), 1)[0],
                   1 + 0.5 * GaussianNoise::StandardNormal(9, 0));
}

TEST(GaussianNoise, SeedIsExactOverItsWholeRange) {
  // 2^64 - 1 is no double (as one it would round to 2^64, as would its neighbour 2^64 - 2):
  // the block draws from the 64-bit word itself.
  constexpr std::uint64_t kSeed = 0xffffffffffffffffULL;
  const auto noise = StandardBlocks().Make("GaussianNoise", {{"seed", kSeed}});
  EXPECT_EQ(Draws(dynamic_cast<const GaussianNoise&>(*noise), 1)[0],
            GaussianNoise::StandardNormal(kSeed, 0));
  EXPECT_NE(GaussianNoise::StandardNormal(kSeed, 0), GaussianNoise::StandardNormal(kSeed - 1, 0));
}

TEST(GaussianNoise, RejectsBadParameters) {
  using S = GaussianNoiseSettings;
  ExpectParameterError([] { GaussianNoise(S{.variance = -1}); }, "variance",
                       "must be non-negative");
  ExpectParameterError([] { GaussianNoise(S{.period = 0}); }, "period", "must be positive");
  ExpectParameterError([] { GaussianNoise(S{.period = INFINITY}); }, "period", "finite");
  ExpectParameterError([] { GaussianNoise(S{.offset = -0.1}); }, "offset", "must be non-negative");
  ExpectParameterError([] { GaussianNoise(S{.mean = NAN}); }, "mean", "must be finite, got nan");
}

}  // namespace
}  // namespace blocksim
