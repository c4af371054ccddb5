// The statistics of sampled values, drawn through StudyRun as a runner draws them.
//
// Tolerances are 4 standard errors: a correct implementation fails one with probability about
// 6e-5 for a given seed, and the seeds here are fixed, so a test that passes once passes always;
// a wrong scale, shift or transform moves a statistic by far more. With n draws of a variable
// of standard deviation sd and fourth central moment m4:
//   SE(mean) = sd / sqrt(n),   SE(variance) = sqrt((m4 - sd^4) / n)
// (for a normal, m4 = 3 sd^4, so SE(variance) = sd^2 sqrt(2 / n)).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/study/standard_normal.h"
#include "core/study/study_runs.h"

namespace blocksim {
namespace {

constexpr int kDraws = 10000;

struct Moments {
  double mean = 0;
  double variance = 0;
};

Moments MomentsOf(const std::vector<double>& x) {
  Moments m;
  for (double v : x) m.mean += v;
  m.mean /= x.size();
  for (double v : x) m.variance += (v - m.mean) * (v - m.mean);
  m.variance /= x.size() - 1;
  return m;
}

// Draws `count` samples of every parameter; values[p][s].
std::vector<std::vector<double>> Draw(const std::vector<SampledParameter>& parameters, int count,
                                      SampleMethod method = SampleMethod::kRandom) {
  StudyDefinition study;
  study.seed = 20260101;
  study.samples = Samples{count, method, parameters};
  std::vector<std::vector<double>> values(parameters.size());
  for (int k = 0; k < RunCount(study); ++k) {
    const RunPoint run = StudyRun(study, k);
    for (std::size_t p = 0; p < parameters.size(); ++p) values[p].push_back(run.values[p].second);
  }
  return values;
}

double Density(double z) { return std::exp(-z * z / 2) / std::sqrt(2 * std::numbers::pi); }

TEST(StudyStatisticsTest, UniformNormalAndLogNormalMoments) {
  const auto values = Draw({{"R", UniformDistribution{0.12, 0.19}},
                            {"J", NormalDistribution{0.2752, 0.02, {}}},
                            {"b", LogNormalDistribution{-0.94, 0.1, {}}}},
                           kDraws);
  const double n = kDraws;

  // Uniform on [lo, hi], width h = 0.07: mean (lo + hi) / 2, variance h^2 / 12, m4 = h^4 / 80.
  const double h = 0.07;
  const Moments uniform = MomentsOf(values[0]);
  EXPECT_NEAR(uniform.mean, 0.155, 4 * (h / std::sqrt(12.0)) / std::sqrt(n));
  EXPECT_NEAR(uniform.variance, h * h / 12, 4 * std::sqrt((1.0 / 80 - 1.0 / 144) / n) * h * h);
  EXPECT_TRUE(std::all_of(values[0].begin(), values[0].end(),
                          [](double x) { return x >= 0.12 && x <= 0.19; }));

  // Normal(0.2752, 0.02).
  const Moments normal = MomentsOf(values[1]);
  EXPECT_NEAR(normal.mean, 0.2752, 4 * 0.02 / std::sqrt(n));
  EXPECT_NEAR(normal.variance, 0.02 * 0.02, 4 * 0.02 * 0.02 * std::sqrt(2 / n));

  // Lognormal(mu, sigma): log x ~ Normal(mu, sigma), so its log moments are the normal's, and
  // E x = exp(mu + sigma^2 / 2), Var x = (exp(sigma^2) - 1) exp(2 mu + sigma^2).
  const double mu = -0.94;
  const double sigma = 0.1;
  const Moments lognormal = MomentsOf(values[2]);
  const double variance = (std::exp(sigma * sigma) - 1) * std::exp(2 * mu + sigma * sigma);
  EXPECT_NEAR(lognormal.mean, std::exp(mu + sigma * sigma / 2), 4 * std::sqrt(variance / n));
  std::vector<double> logs;
  for (double x : values[2]) logs.push_back(std::log(x));
  const Moments log_moments = MomentsOf(logs);
  EXPECT_NEAR(log_moments.mean, mu, 4 * sigma / std::sqrt(n));
  EXPECT_NEAR(log_moments.variance, sigma * sigma, 4 * sigma * sigma * std::sqrt(2 / n));
}

TEST(StudyStatisticsTest, ParametersAreDrawnIndependently) {
  const auto values =
      Draw({{"a", UniformDistribution{0, 1}}, {"b", UniformDistribution{0, 1}}}, kDraws);
  // The correlation of independent draws has standard error 1 / sqrt(n).
  const Moments a = MomentsOf(values[0]);
  const Moments b = MomentsOf(values[1]);
  double covariance = 0;
  for (int i = 0; i < kDraws; ++i) covariance += (values[0][i] - a.mean) * (values[1][i] - b.mean);
  covariance /= kDraws - 1;
  EXPECT_NEAR(covariance / std::sqrt(a.variance * b.variance), 0, 4 / std::sqrt(1.0 * kDraws));
}

// The mean and variance of Normal(mean, sd) truncated to [lo, hi]: with a = (lo - mean) / sd,
// b = (hi - mean) / sd, P = Phi(b) - Phi(a) and phi the standard density,
//   E x   = mean + sd (phi(a) - phi(b)) / P
//   Var x = sd^2 (1 + (a phi(a) - b phi(b)) / P - ((phi(a) - phi(b)) / P)^2)
Moments TruncatedMoments(double mean, double sd, double lo, double hi) {
  const double a = (lo - mean) / sd;
  const double b = (hi - mean) / sd;
  const double p = NormalCdf(b) - NormalCdf(a);
  const double shift = (Density(a) - Density(b)) / p;
  return {mean + sd * shift, sd * sd * (1 + (a * Density(a) - b * Density(b)) / p - shift * shift)};
}

TEST(StudyStatisticsTest, TruncatedDrawsStayInsideAndHaveTheTruncatedMean) {
  const auto values = Draw({{"Kt", NormalDistribution{1.1882, 0.05, Interval{1.15, 1.3}}},
                            {"tail", NormalDistribution{0, 1, Interval{1, 3}}},
                            {"b", LogNormalDistribution{-0.94, 0.1, Interval{0.35, 0.4}}}},
                           kDraws);
  const double n = kDraws;
  const struct { double mean, sd, lo, hi; } normals[] = {{1.1882, 0.05, 1.15, 1.3}, {0, 1, 1, 3}};
  for (int p = 0; p < 2; ++p) {
    const auto& d = normals[p];
    EXPECT_TRUE(std::all_of(values[p].begin(), values[p].end(),
                            [&](double x) { return x >= d.lo && x <= d.hi; }));
    const Moments expected = TruncatedMoments(d.mean, d.sd, d.lo, d.hi);
    EXPECT_NEAR(MomentsOf(values[p]).mean, expected.mean, 4 * std::sqrt(expected.variance / n))
        << p;
  }
  // A truncated lognormal's log is a truncated normal, on [log lo, log hi].
  EXPECT_TRUE(std::all_of(values[2].begin(), values[2].end(),
                          [](double x) { return x >= 0.35 && x <= 0.4; }));
  std::vector<double> logs;
  for (double x : values[2]) logs.push_back(std::log(x));
  const Moments expected = TruncatedMoments(-0.94, 0.1, std::log(0.35), std::log(0.4));
  EXPECT_NEAR(MomentsOf(logs).mean, expected.mean, 4 * std::sqrt(expected.variance / n));
}

TEST(StudyStatisticsTest, LatinHypercubeHitsEveryStratumOfEveryParameterOnce) {
  constexpr int kStrata = 1000;
  const auto values = Draw({{"R", UniformDistribution{0.12, 0.19}},
                            {"J", NormalDistribution{0.2752, 0.02, {}}},
                            {"x", UniformDistribution{-1, 1}}},
                           kStrata, SampleMethod::kLatinHypercube);
  // The stratum of a value is floor(F(x) N), F the parameter's CDF.
  const auto check = [&](const std::vector<double>& x, auto cdf) {
    std::vector<int> hits(kStrata, 0);
    for (double v : x) ++hits[std::min(kStrata - 1, static_cast<int>(cdf(v) * kStrata))];
    for (int i = 0; i < kStrata; ++i) ASSERT_EQ(hits[i], 1) << "stratum " << i;
  };
  check(values[0], [](double v) { return (v - 0.12) / 0.07; });
  check(values[1], [](double v) { return NormalCdf((v - 0.2752) / 0.02); });
  check(values[2], [](double v) { return (v + 1) / 2; });

  // Each parameter has its own permutation: the strata of two parameters are uncorrelated
  // (standard error 1 / sqrt(N)), where one shared permutation would correlate them fully.
  const Moments r = MomentsOf(values[0]);
  const Moments x = MomentsOf(values[2]);
  double covariance = 0;
  for (int i = 0; i < kStrata; ++i) covariance += (values[0][i] - r.mean) * (values[2][i] - x.mean);
  covariance /= kStrata - 1;
  EXPECT_NEAR(covariance / std::sqrt(r.variance * x.variance), 0, 4 / std::sqrt(1.0 * kStrata));
}

TEST(StudyStatisticsTest, LatinHypercubeMeanIsFarCloserThanRandom) {
  // For a uniform of width h, sample s lies at lo + h (pi(s) + j_s) / N with j_s uniform on
  // (0, 1). The pi(s) sum to N (N - 1) / 2, so mean - (lo + h / 2) = h (mean(j) - 1/2) / N,
  // with SE(mean(j)) = 1 / sqrt(12 N): N times closer than random sampling's h / sqrt(12 N).
  constexpr int kSamples = 1000;
  const double h = 0.07;
  const auto values =
      Draw({{"R", UniformDistribution{0.12, 0.19}}}, kSamples, SampleMethod::kLatinHypercube);
  EXPECT_NEAR(MomentsOf(values[0]).mean, 0.155, 4 * h / (kSamples * std::sqrt(12.0 * kSamples)));
}

}  // namespace
}  // namespace blocksim
