#include "blocks/math/gain.h"

#include "blocks/parameter_checks.h"

namespace blocksim {
namespace {

constexpr char kType[] = "Gain";

}  // namespace

Gain::Gain(double k, int width) : Block(kType), k_(k) {
  DeclareInput("u", CheckWidth(kType, width));
  DeclareOutput("y", width, "", Feedthrough::All());
}

Gain::Gain(const Parameters& parameters)
    : Gain(parameters.GetNumber("k"), parameters.GetInteger("width")) {}

BlockType Gain::Describe() {
  return {kType,
          "math",
          "Multiplies its input by a constant.",
          "y = k * u",
          {Number("k", 1.0, "", "the gain"), Integer("width", 1, "the width of u and y")},
          [](const Parameters& p) { return std::make_unique<Gain>(p); }};
}

void Gain::CalcOutput(int, const Context& context, VectorRef output) const {
  output = k_ * context.input(0);
}

}  // namespace blocksim
