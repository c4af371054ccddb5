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
    : ElementSignBlock(Table().block_type(), Table().Check(settings).width) {}

BlockType Sign::Describe() {
  return DescribeBlock<Sign>(Table(), BlockCategory::kNonlinear,
                             "The signum of its input, with sgn(0) = 0.",
                             "y = +1 if u > 0, 0 if u = 0, -1 if u < 0");
}

void Sign::CalcOutput(int, const Context& context, VectorRef output) const {
  for (Eigen::Index i = 0; i < output.size(); ++i) output[i] = HeldSign(context, i);
}

}  // namespace blocksim
