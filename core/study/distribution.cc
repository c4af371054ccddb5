#include "core/study/distribution.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <string>
#include <type_traits>

#include "core/base/numbers.h"
#include "core/study/standard_normal.h"

namespace blocksim {
namespace {

// Two significant digits, for a probability in a message.
std::string Rounded(double value) {
  char buffer[32];
  const auto result =
      std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::general, 2);
  return std::string(buffer, result.ptr);
}

std::string Pair(double first, double second) {
  return FormatNumber(first) + " " + FormatNumber(second);
}

// Where a truncation interval falls on the standard normal's axis.
Interval StandardBounds(const NormalDistribution& normal) {
  return {(normal.truncate->low - normal.mean) / normal.standard_deviation,
          (normal.truncate->high - normal.mean) / normal.standard_deviation};
}
Interval StandardBounds(const LogNormalDistribution& lognormal) {
  return {(std::log(lognormal.truncate->low) - lognormal.mu) / lognormal.sigma,
          (std::log(lognormal.truncate->high) - lognormal.mu) / lognormal.sigma};
}

// Phi(b) - Phi(a), and Phi^-1(Phi(a) + u (Phi(b) - Phi(a))), both below the mean (see the
// header): mirroring makes a + b <= 0, hence Phi(a) <= 1/2.
double StandardProbability(Interval z) {
  if (z.low + z.high > 0) return StandardProbability({-z.high, -z.low});
  return NormalCdf(z.high) - NormalCdf(z.low);
}
double TruncatedStandardQuantile(Interval z, double u) {
  if (z.low + z.high > 0) return -TruncatedStandardQuantile({-z.high, -z.low}, 1 - u);
  const double low = NormalCdf(z.low);
  return NormalQuantile(low + u * (NormalCdf(z.high) - low));
}

template <class Shape>
double StandardQuantile(const Shape& shape, double u) {
  return shape.truncate ? TruncatedStandardQuantile(StandardBounds(shape), u) : NormalQuantile(u);
}

double Clamp(double value, const std::optional<Interval>& interval) {
  return interval ? std::clamp(value, interval->low, interval->high) : value;
}

// The checks a normal and a lognormal share: a positive scale and a sound truncation.
template <class Shape>
std::optional<FieldProblem> CheckNormalShape(const Shape& shape, const std::string& name,
                                             double location, double scale,
                                             const std::string& scale_name) {
  if (!std::isfinite(location) || !std::isfinite(scale)) {
    return FieldProblem{name, "needs finite numbers, got " + Pair(location, scale)};
  }
  if (!(scale > 0)) {
    return FieldProblem{name, "needs a positive " + scale_name + ", got " + FormatNumber(scale)};
  }
  if (!shape.truncate) return std::nullopt;
  const Interval& interval = *shape.truncate;
  const std::string written = Pair(interval.low, interval.high);
  const std::string bracketed =
      "[" + FormatNumber(interval.low) + ", " + FormatNumber(interval.high) + "]";
  if (!std::isfinite(interval.low) || !std::isfinite(interval.high)) {
    return FieldProblem{"truncate", "needs finite numbers, got " + written};
  }
  if (!(interval.low < interval.high)) {
    return FieldProblem{"truncate", "needs low < high, got " + written};
  }
  if (std::is_same_v<Shape, LogNormalDistribution> && !(interval.low > 0)) {
    return FieldProblem{"truncate", "of a lognormal needs a positive low end, got " + written};
  }
  const double probability = StandardProbability(StandardBounds(shape));
  if (!(probability >= kMinTruncatedProbability)) {
    return FieldProblem{"truncate", "holds a probability of " + Rounded(probability) + " under " +
                                        name + " " + Pair(location, scale) + ", less than " +
                                        Rounded(kMinTruncatedProbability) +
                                        ": almost no draw falls in " + bracketed +
                                        " (check the interval and its units)"};
  }
  return std::nullopt;
}

}  // namespace

std::string_view DistributionName(const Distribution& distribution) {
  constexpr std::string_view kNames[] = {"uniform", "normal", "lognormal"};
  return kNames[distribution.index()];
}

std::optional<FieldProblem> CheckDistribution(const Distribution& distribution) {
  const std::string name(DistributionName(distribution));
  if (const auto* uniform = std::get_if<UniformDistribution>(&distribution)) {
    const std::string written = Pair(uniform->low, uniform->high);
    if (!std::isfinite(uniform->low) || !std::isfinite(uniform->high)) {
      return FieldProblem{name, "needs finite numbers, got " + written};
    }
    if (!(uniform->low < uniform->high)) {
      return FieldProblem{name, "needs low < high, got " + written};
    }
    return std::nullopt;
  }
  if (const auto* normal = std::get_if<NormalDistribution>(&distribution)) {
    return CheckNormalShape(*normal, name, normal->mean, normal->standard_deviation,
                            "standard deviation");
  }
  const auto& lognormal = std::get<LogNormalDistribution>(distribution);
  return CheckNormalShape(lognormal, name, lognormal.mu, lognormal.sigma,
                          "sigma (the standard deviation of log x)");
}

double Quantile(const Distribution& distribution, double u) {
  if (const auto* uniform = std::get_if<UniformDistribution>(&distribution)) {
    return std::clamp(uniform->low + u * (uniform->high - uniform->low), uniform->low,
                      uniform->high);
  }
  if (const auto* normal = std::get_if<NormalDistribution>(&distribution)) {
    return Clamp(normal->mean + normal->standard_deviation * StandardQuantile(*normal, u),
                 normal->truncate);
  }
  const auto& lognormal = std::get<LogNormalDistribution>(distribution);
  return Clamp(std::exp(lognormal.mu + lognormal.sigma * StandardQuantile(lognormal, u)),
               lognormal.truncate);
}

}  // namespace blocksim
