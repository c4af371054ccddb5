#include "blocks/math/sum.h"

#include "blocks/parameter_checks.h"

namespace blocksim {
namespace {

const ParameterTable<SumSettings>& Table() {
  static const ParameterTable<SumSettings> table(
      "Sum",
      {Field("signs", &SumSettings::signs, "", "one '+' or '-' per input, e.g. \"+-\" for u1 - u2"),
       Field("width", &SumSettings::width, "", "the width of every input and of y")
           .Rule(PortWidth())});
  return table;
}

}  // namespace

Sum::Sum(const SumSettings& settings)
    : Block(Table().block_type()),
      signs_(ParseOperators(type(), Table().Check(settings).signs, '+', '-', "signs")) {
  for (size_t i = 0; i < signs_.size(); ++i) {
    inputs_.push_back(DeclareInput("u" + std::to_string(i + 1), settings.width));
  }
  DeclareOutput("y", settings.width, "", Feedthrough::All());
}

BlockType Sum::Describe() {
  return DescribeBlock<Sum>(Table(), BlockCategory::kMath,
                            "Adds and subtracts its inputs, one input u1, u2, ... per sign.",
                            "y = s_1 * u1 + ... + s_n * un, s_i = +1 for '+', -1 for '-'");
}

void Sum::CalcOutput(int, const Context& context, VectorRef output) const {
  // Most sums are of scalars: added as numbers, in the same order, not as vector expressions.
  if (output.size() == 1) {
    double sum = 0;
    for (size_t i = 0; i < signs_.size(); ++i) sum += signs_[i] * context.input_value(inputs_[i]);
    output[0] = sum;
    return;
  }
  output.setZero();
  for (size_t i = 0; i < signs_.size(); ++i) output += signs_[i] * context.input(inputs_[i]);
}

}  // namespace blocksim
