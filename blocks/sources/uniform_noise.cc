#include "blocks/sources/uniform_noise.h"

#include "core/base/hash64.h"
#include "core/base/numbers.h"

namespace blocksim {
namespace {

const ParameterTable<UniformNoiseSettings>& Table() {
  using S = UniformNoiseSettings;
  static const ParameterTable<S> table(
      "UniformNoise",
      {Field("minimum", &S::minimum, "", "the lowest value"),
       Field("maximum", &S::maximum, "", "the bound the values stay below, at least minimum"),
       Field("seed", &S::seed, "", "selects the sequence; equal seeds give equal sequences"),
       Field("period", &S::period, "s", "the time between draws").Rule(Positive()),
       Field("offset", &S::offset, "s", "the time of the first draw").Rule(NonNegative())});
  return table;
}

// The draw from the stream's key, Mix64(seed): 53 bits, the precision of a double in [0, 1).
double UnitDrawOfKey(std::uint64_t key, std::uint64_t index) {
  return static_cast<double>(SplitMix64Word(key, index) >> 11) * 0x1.0p-53;
}

}  // namespace

UniformNoise::UniformNoise(const UniformNoiseSettings& settings)
    : NoiseSource(Table().block_type(), Table().Check(settings).seed,
                  (settings.minimum + settings.maximum) / 2, {settings.period, settings.offset}),
      settings_(settings) {
  if (settings_.maximum < settings_.minimum) {
    FailParameter(type(), "maximum",
                  "must be at least minimum, got minimum = " + FormatNumber(settings_.minimum) +
                      " and maximum = " + FormatNumber(settings_.maximum));
  }
}

BlockType UniformNoise::Describe() {
  return DescribeBlock<UniformNoise>(
      Table(), BlockCategory::kSources,
      "Uniformly distributed values drawn at sample hits and held in between, reproducible "
      "from a seed.",
      "at t_k = offset + k * period: y = minimum + (maximum - minimum) w_k, w_k ~ U[0, 1) a "
      "function of (seed, k); held until t_(k+1)");
}

double UniformNoise::UnitDraw(std::uint64_t seed, std::uint64_t index) {
  return UnitDrawOfKey(Mix64(seed), index);
}

double UniformNoise::Draw(std::uint64_t key, std::uint64_t index) const {
  return settings_.minimum + (settings_.maximum - settings_.minimum) * UnitDrawOfKey(key, index);
}

}  // namespace blocksim
