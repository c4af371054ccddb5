#include "blocks/math/abs.h"

namespace blocksim {
namespace {

const ParameterTable<AbsSettings>& Table() {
  static const ParameterTable<AbsSettings> table(
      "Abs", {Field("width", &AbsSettings::width, "", "the width of u and y").Rule(PortWidth())});
  return table;
}

}  // namespace

Abs::Abs(const AbsSettings& settings)
    : ElementSignBlock(Table().block_type(), Table().Check(settings).width) {}

BlockType Abs::Describe() {
  return DescribeBlock<Abs>(Table(), BlockCategory::kMath,
                            "The absolute value of its input, element by element.", "y = |u|");
}

void Abs::CalcOutput(int, const Context& context, VectorRef output) const {
  const ConstVectorRef u = context.input(u_);
  for (Eigen::Index i = 0; i < u.size(); ++i) output[i] = HeldSign(context, i) < 0 ? -u[i] : u[i];
}

}  // namespace blocksim
