#include "blocks/nonlinear/sign.h"

namespace blocksim {
namespace {

const ParameterTable<SignSettings>& Table() {
  static const ParameterTable<SignSettings> table(
      "Sign", {Field("width", &SignSettings::width, "", "the width of u and y").Rule(PortWidth())});
  return table;
}

}  // namespace

Sign::Sign(const SignSettings& settings)
    : Block(Table().block_type()), u_(DeclareInput("u", Table().Check(settings).width)) {
  DeclareOutput("y", settings.width, "", Feedthrough::All());
  DeclareZeroCrossings(settings.width);
}

BlockType Sign::Describe() {
  return DescribeBlock<Sign>(Table(), BlockCategory::kNonlinear,
                             "The signum of its input, with sgn(0) = 0.",
                             "y = +1 if u > 0, 0 if u = 0, -1 if u < 0");
}

void Sign::CalcOutput(int, const Context& context, VectorRef output) const {
  for (Eigen::Index i = 0; i < output.size(); ++i) output[i] = context.mode(static_cast<int>(i));
}

void Sign::CalcZeroCrossings(const Context& context, VectorRef functions) const {
  functions = context.input(u_);
}

}  // namespace blocksim
