#include "blocks/math/sum.h"

#include "blocks/parameter_checks.h"

namespace blocksim {
namespace {

constexpr char kType[] = "Sum";

}  // namespace

Sum::Sum(const std::string& signs, int width)
    : Block(kType), signs_(ParseOperators(kType, signs, '+', '-', "signs")) {
  CheckWidth(kType, width);
  for (size_t i = 0; i < signs_.size(); ++i) DeclareInput("u" + std::to_string(i + 1), width);
  DeclareOutput("y", width, "", Feedthrough::All());
}

Sum::Sum(const Parameters& parameters)
    : Sum(parameters.GetText("signs"), parameters.GetInteger("width")) {}

BlockType Sum::Describe() {
  return {kType,
          "math",
          "Adds and subtracts its inputs, one input u1, u2, ... per sign.",
          "y = s_1 * u1 + ... + s_n * un, s_i = +1 for '+', -1 for '-'",
          {Text("signs", "++", "one '+' or '-' per input, e.g. \"+-\" for u1 - u2"),
           Integer("width", 1, "the width of every input and of y")},
          [](const Parameters& p) { return std::make_unique<Sum>(p); }};
}

void Sum::CalcOutput(int, const Context& context, VectorRef output) const {
  output.setZero();
  for (size_t i = 0; i < signs_.size(); ++i) {
    output += signs_[i] * context.input(static_cast<int>(i));
  }
}

}  // namespace blocksim
