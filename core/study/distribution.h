#pragma once
// The distributions a study samples parameters from, each defined by its quantile function
// Q(u) (the inverse CDF) on u in (0, 1): a random draw is Q(u) for a uniform u, and a Latin
// hypercube draw is Q of a u stratified over (0, 1), whatever the distribution.
//
//   uniform(low, high):           Q(u) = low + u (high - low)
//   normal(mean, sd):             Q(u) = mean + sd Phi^-1(u)
//   lognormal(mu, sigma):         Q(u) = exp(mu + sigma Phi^-1(u))     (log x ~ normal(mu, sigma))
//
// A normal or lognormal may be truncated to [low, high]; it is drawn by the inverse CDF, not by
// resampling, so one u gives one value (a draw never loops, and stratification carries over).
// With a = (low - mean) / sd and b = (high - mean) / sd (for a lognormal, log low and log high
// in place of low and high):
//   Q(u) = mean + sd Phi^-1(Phi(a) + u (Phi(b) - Phi(a)))
// An interval whose centre lies above the mean is mapped to its mirror image below it,
//   Phi^-1(Phi(a) + u (Phi(b) - Phi(a))) = -Phi^-1(Phi(-b) + (1 - u) (Phi(-a) - Phi(-b))),
// so that Phi is always evaluated where it is at most 1/2 and keeps its relative precision far
// out in the tails. The interval must hold a probability P = Phi(b) - Phi(a) of at least
// kMinTruncatedProbability: a smaller one is almost surely a mistake (an interval more than
// 4.7 standard deviations from the mean, or a unit slip), and above it the sum Phi(a) + u P,
// where Phi(a) <= 1/2, still resolves P into more than 2^53 * 1e-6, about 9e9, steps. Each
// value is finally clamped to [low, high] against rounding.

#include <optional>
#include <string_view>
#include <variant>

#include "core/study/study_problem.h"

namespace blocksim {

inline constexpr double kMinTruncatedProbability = 1e-6;

struct Interval {
  double low = 0;
  double high = 1;
};

struct UniformDistribution {
  double low = 0;
  double high = 1;
};

struct NormalDistribution {
  double mean = 0;
  double standard_deviation = 1;
  std::optional<Interval> truncate;
};

// log(x) is normal with mean mu and standard deviation sigma.
struct LogNormalDistribution {
  double mu = 0;
  double sigma = 1;
  std::optional<Interval> truncate;  // of x itself; 0 < low
};

using Distribution = std::variant<UniformDistribution, NormalDistribution, LogNormalDistribution>;

// "uniform", "normal" or "lognormal": the attribute that gives it in a study file.
std::string_view DistributionName(const Distribution& distribution);

// The first problem: bounds out of order, a deviation that is not positive, a number that is
// not finite, a truncation interval of negligible probability. The field is the distribution's
// name or "truncate".
std::optional<FieldProblem> CheckDistribution(const Distribution& distribution);

// Q(u) for u in (0, 1), of a distribution CheckDistribution accepts.
double Quantile(const Distribution& distribution, double u);

}  // namespace blocksim
