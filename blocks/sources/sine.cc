#include "blocks/sources/sine.h"

#include <cmath>

namespace blocksim {
namespace {

const ParameterTable<SineSettings>& Table() {
  using S = SineSettings;
  static const ParameterTable<S> table(
      "Sine", {Field("amplitude", &S::amplitude, "", "the peak deviation from the bias"),
               Field("frequency", &S::frequency, "rad/s", "the angular frequency"),
               Field("phase", &S::phase, "rad", "the phase at t = 0"),
               Field("bias", &S::bias, "", "the mean value")});
  return table;
}

}  // namespace

Sine::Sine(const SineSettings& settings)
    : Block(Table().block_type()), settings_(Table().Check(settings)) {
  DeclareOutput("y", 1, "", Feedthrough::None());
}

BlockType Sine::Describe() {
  return DescribeBlock<Sine>(Table(), BlockCategory::kSources,
                             "A sinusoid with amplitude, angular frequency, phase and bias.",
                             "y = amplitude * sin(frequency * t + phase) + bias");
}

void Sine::CalcOutput(int, const Context& context, VectorRef output) const {
  const SineSettings& s = settings_;
  output[0] = s.amplitude * std::sin(s.frequency * context.time() + s.phase) + s.bias;
}

}  // namespace blocksim
