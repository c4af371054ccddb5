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
    : Block(Table().block_type()),
      settings_(Table().Check(settings)),
      stream_key_(Mix64(settings_.seed)) {
  if (settings_.maximum < settings_.minimum) {
    FailParameter(type(), "maximum",
                  "must be at least minimum, got minimum = " + FormatNumber(settings_.minimum) +
                      " and maximum = " + FormatNumber(settings_.maximum));
  }
  DeclareOutput("y", 1, "", Feedthrough::None());
  DeclareDiscreteState(Eigen::Vector2d((settings_.minimum + settings_.maximum) / 2, 0),
                       {settings_.period, settings_.offset}, {"value", "count"});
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

void UniformNoise::CalcOutput(int, const Context& context, VectorRef output) const {
  output[0] = context.discrete_state()[0];
}

void UniformNoise::CalcDiscreteUpdate(const Context& context, VectorRef next_state) const {
  const double count = context.discrete_state()[1];
  const double w = UnitDrawOfKey(stream_key_, static_cast<std::uint64_t>(count));
  next_state[0] = settings_.minimum + (settings_.maximum - settings_.minimum) * w;
  next_state[1] = count + 1;
}

}  // namespace blocksim
