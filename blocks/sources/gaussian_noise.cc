#include "blocks/sources/gaussian_noise.h"

#include <cmath>
#include <random>

#include "core/base/hash64.h"

namespace blocksim {
namespace {

const ParameterTable<GaussianNoiseSettings>& Table() {
  using S = GaussianNoiseSettings;
  static const ParameterTable<S> table(
      "GaussianNoise",
      {Field("mean", &S::mean, "", "the mean of the values"),
       Field("variance", &S::variance, "", "the variance of the values (0 gives the mean)")
           .Rule(NonNegative()),
       Field("seed", &S::seed, "", "selects the sequence; equal seeds give equal sequences"),
       Field("period", &S::period, "s", "the time between draws").Rule(Positive()),
       Field("offset", &S::offset, "s", "the time of the first draw").Rule(NonNegative())});
  return table;
}

}  // namespace

GaussianNoise::GaussianNoise(const GaussianNoiseSettings& settings)
    : Block(Table().block_type()),
      settings_(Table().Check(settings)),
      standard_deviation_(std::sqrt(settings_.variance)) {
  DeclareOutput("y", 1, "", Feedthrough::None());
  DeclareDiscreteState(Eigen::Vector2d(settings_.mean, 0), {settings_.period, settings_.offset},
                       {"value", "count"});
}

BlockType GaussianNoise::Describe() {
  return DescribeBlock<GaussianNoise>(
      Table(), BlockCategory::kSources,
      "Normally distributed values drawn at sample hits and held in between, reproducible "
      "from a seed.",
      "at t_k = offset + k * period: y = mean + sqrt(variance) * z_k, z_k ~ N(0, 1) a "
      "function of (seed, k); held until t_(k+1); y = mean before the first hit");
}

double GaussianNoise::StandardNormal(std::uint64_t seed, std::uint64_t index) {
  // Mix64 makes every bit of the engine's seed depend on every bit of (seed, index), so
  // neighbouring pairs seed unrelated engines.
  std::mt19937_64 engine(Mix64(Mix64(seed) + index));
  return std::normal_distribution<double>(0.0, 1.0)(engine);
}

void GaussianNoise::CalcOutput(int, const Context& context, VectorRef output) const {
  output[0] = context.discrete_state()[0];
}

void GaussianNoise::CalcDiscreteUpdate(const Context& context, VectorRef next_state) const {
  const double count = context.discrete_state()[1];
  next_state[0] =
      settings_.mean +
      standard_deviation_ * StandardNormal(settings_.seed, static_cast<std::uint64_t>(count));
  next_state[1] = count + 1;
}

}  // namespace blocksim
