#include "blocks/sources/chirp.h"

#include <cmath>
#include <numbers>

namespace blocksim {
namespace {

const ParameterTable<ChirpSettings>& Table() {
  using S = ChirpSettings;
  static const ParameterTable<S> table(
      "Chirp", {Field("amplitude", &S::amplitude, "", "the peak value"),
                Field("f0", &S::f0, "Hz", "the frequency at t = 0").Rule(NonNegative()),
                Field("f1", &S::f1, "Hz", "the frequency at t = sweep_time").Rule(NonNegative()),
                Field("sweep_time", &S::sweep_time, "s", "the time the sweep from f0 to f1 takes")
                    .Rule(Positive())});
  return table;
}

}  // namespace

Chirp::Chirp(const ChirpSettings& settings)
    : Block(Table().block_type()), settings_(Table().Check(settings)) {
  DeclareOutput("y", 1, "", Feedthrough::None());
}

BlockType Chirp::Describe() {
  return DescribeBlock<Chirp>(Table(), BlockCategory::kSources,
                              "A sine sweeping linearly in frequency from f0 to f1.",
                              "y = amplitude sin(2 pi (f0 t + (f1 - f0) t^2 / (2 sweep_time)))");
}

void Chirp::CalcOutput(int, const Context& context, VectorRef output) const {
  const double t = context.time();
  const double cycles =
      settings_.f0 * t + (settings_.f1 - settings_.f0) * t * t / (2 * settings_.sweep_time);
  output[0] = settings_.amplitude * std::sin(2 * std::numbers::pi * cycles);
}

}  // namespace blocksim
