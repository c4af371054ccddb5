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

// A stretch of the block's SplitMix64 stream, as a uniform random bit generator.
class StreamWords {
 public:
  using result_type = std::uint64_t;
  StreamWords(std::uint64_t key, std::uint64_t position) : key_(key), position_(position) {}
  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return ~result_type{0}; }
  result_type operator()() { return SplitMix64Word(key_, position_++); }

 private:
  std::uint64_t key_;
  std::uint64_t position_;
};

// Each draw's stretch: more words than a draw ever takes (the polar method's rejection loop
// takes 2.55 on average; needing 2^32 has probability about 0.21^(2^31)).
constexpr int kWordsPerDrawLog2 = 32;

}  // namespace

GaussianNoise::GaussianNoise(const GaussianNoiseSettings& settings)
    : NoiseSource(Table().block_type(), Table().Check(settings).seed, settings.mean,
                  {settings.period, settings.offset}),
      settings_(settings),
      standard_deviation_(std::sqrt(settings_.variance)) {}

BlockType GaussianNoise::Describe() {
  return DescribeBlock<GaussianNoise>(
      Table(), BlockCategory::kSources,
      "Normally distributed values drawn at sample hits and held in between, reproducible "
      "from a seed.",
      "at t_k = offset + k * period: y = mean + sqrt(variance) * z_k, z_k ~ N(0, 1) a "
      "function of (seed, k); held until t_(k+1); y = mean before the first hit");
}

double GaussianNoise::StandardNormal(std::uint64_t seed, std::uint64_t index) {
  return StandardNormalOfKey(Mix64(seed), index);
}

double GaussianNoise::StandardNormalOfKey(std::uint64_t key, std::uint64_t index) {
  StreamWords words(key, index << kWordsPerDrawLog2);
  return std::normal_distribution<double>(0.0, 1.0)(words);
}

double GaussianNoise::Draw(std::uint64_t key, std::uint64_t index) const {
  return settings_.mean + standard_deviation_ * StandardNormalOfKey(key, index);
}

}  // namespace blocksim
