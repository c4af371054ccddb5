#include "blocks/nonlinear/sign.h"

#include "blocks/parameter_checks.h"

namespace blocksim {
namespace {

constexpr char kType[] = "Sign";

}  // namespace

Sign::Sign(int width) : Block(kType) {
  DeclareInput("u", CheckWidth(kType, width));
  DeclareOutput("y", width, "", Feedthrough::All());
  DeclareZeroCrossings(width);
}

Sign::Sign(const Parameters& parameters) : Sign(parameters.GetInteger("width")) {}

BlockType Sign::Describe() {
  return {kType,
          "nonlinear",
          "The signum of its input, with sgn(0) = 0.",
          "y = +1 if u > 0, 0 if u = 0, -1 if u < 0",
          {Integer("width", 1, "the width of u and y")},
          [](const Parameters& p) { return std::make_unique<Sign>(p); }};
}

void Sign::CalcOutput(int, const Context& context, VectorRef output) const {
  for (Eigen::Index i = 0; i < output.size(); ++i) output[i] = context.mode(static_cast<int>(i));
}

void Sign::CalcZeroCrossings(const Context& context, VectorRef functions) const {
  functions = context.input(0);
}

}  // namespace blocksim
