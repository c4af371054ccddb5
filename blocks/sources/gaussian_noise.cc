#include "blocks/sources/gaussian_noise.h"

#include <cmath>
#include <random>

#include "blocks/parameter_checks.h"
#include "core/numbers.h"

namespace blocksim {
namespace {

constexpr char kType[] = "GaussianNoise";

// The SplitMix64 finaliser (Steele, Lea and Flood, 2014): a bijection on 64-bit words in which
// every output bit depends on every input bit, so neighbouring (seed, index) pairs seed unrelated
// engines.
std::uint64_t Mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

double CheckVariance(double variance) {
  if (!(variance >= 0) || !std::isfinite(variance)) {
    FailParameter(kType, "variance",
                  "must be non-negative and finite, got " + FormatNumber(variance));
  }
  return variance;
}

}  // namespace

GaussianNoise::GaussianNoise(double mean, double variance, double period, std::int64_t seed,
                             double offset)
    : Block(kType),
      mean_(mean),
      standard_deviation_(std::sqrt(CheckVariance(variance))),
      seed_(seed) {
  DeclareOutput("y", 1, "", Feedthrough::None());
  DeclareDiscreteState(Eigen::Vector2d(mean, 0), CheckSampleTime(kType, period, offset),
                       {"value", "count"});
}

GaussianNoise::GaussianNoise(const Parameters& parameters)
    : GaussianNoise(parameters.GetNumber("mean"), parameters.GetNumber("variance"),
                    parameters.GetNumber("period"), parameters.GetInteger("seed"),
                    parameters.GetNumber("offset")) {}

BlockType GaussianNoise::Describe() {
  return {kType,
          "sources",
          "Normally distributed values drawn at sample hits and held in between, reproducible "
          "from a seed.",
          "at t_k = offset + k * period: y = mean + sqrt(variance) * z_k, z_k ~ N(0, 1) a "
          "function of (seed, k); held until t_(k+1); y = mean before the first hit",
          {Number("mean", 0.0, "", "the mean of the values"),
           Number("variance", 1.0, "", "the variance of the values (0 gives the mean)"),
           Integer("seed", 0, "selects the sequence; equal seeds give equal sequences"),
           Number("period", 0.1, "s", "the time between draws"),
           Number("offset", 0.0, "s", "the time of the first draw")},
          [](const Parameters& p) { return std::make_unique<GaussianNoise>(p); }};
}

double GaussianNoise::StandardNormal(std::int64_t seed, std::uint64_t index) {
  std::mt19937_64 engine(Mix(Mix(static_cast<std::uint64_t>(seed)) + index));
  return std::normal_distribution<double>(0.0, 1.0)(engine);
}

void GaussianNoise::CalcOutput(int, const Context& context, VectorRef output) const {
  output[0] = context.discrete_state()[0];
}

void GaussianNoise::CalcDiscreteUpdate(const Context& context, VectorRef next_state) const {
  const double count = context.discrete_state()[1];
  next_state[0] =
      mean_ + standard_deviation_ * StandardNormal(seed_, static_cast<std::uint64_t>(count));
  next_state[1] = count + 1;
}

}  // namespace blocksim
