#include "blocks/sources/sine.h"

#include <cmath>

namespace blocksim {
namespace {

constexpr char kType[] = "Sine";

}  // namespace

Sine::Sine(double amplitude, double frequency, double phase, double bias)
    : Block(kType), amplitude_(amplitude), frequency_(frequency), phase_(phase), bias_(bias) {
  DeclareOutput("y", 1, "", Feedthrough::None());
}

Sine::Sine(const Parameters& parameters)
    : Sine(parameters.GetNumber("amplitude"), parameters.GetNumber("frequency"),
           parameters.GetNumber("phase"), parameters.GetNumber("bias")) {}

BlockType Sine::Describe() {
  return {kType,
          "sources",
          "A sinusoid with amplitude, angular frequency, phase and bias.",
          "y = amplitude * sin(frequency * t + phase) + bias",
          {Number("amplitude", 1.0, "", "the peak deviation from the bias"),
           Number("frequency", 1.0, "rad/s", "the angular frequency"),
           Number("phase", 0.0, "rad", "the phase at t = 0"),
           Number("bias", 0.0, "", "the mean value")},
          [](const Parameters& p) { return std::make_unique<Sine>(p); }};
}

void Sine::CalcOutput(int, const Context& context, VectorRef output) const {
  output[0] = amplitude_ * std::sin(frequency_ * context.time() + phase_) + bias_;
}

}  // namespace blocksim
