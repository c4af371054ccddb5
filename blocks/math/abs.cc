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
    : Block(Table().block_type()), u_(DeclareInput("u", Table().Check(settings).width)) {
  DeclareOutput("y", settings.width, "", Feedthrough::All());
  DeclareZeroCrossings(settings.width);
}

BlockType Abs::Describe() {
  return DescribeBlock<Abs>(Table(), BlockCategory::kMath,
                            "The absolute value of its input, element by element.", "y = |u|");
}

void Abs::CalcOutput(int, const Context& context, VectorRef output) const {
  const ConstVectorRef u = context.input(u_);
  for (Eigen::Index i = 0; i < u.size(); ++i) {
    output[i] = context.mode(static_cast<int>(i)) < 0 ? -u[i] : u[i];
  }
}

void Abs::CalcZeroCrossings(const Context& context, VectorRef functions) const {
  functions = context.input(u_);
}

}  // namespace blocksim
