#include "blocks/sources/constant.h"

#include "blocks/parameter_checks.h"

namespace blocksim {
namespace {

const ParameterTable<ConstantSettings>& Table() {
  static const ParameterTable<ConstantSettings> table(
      "Constant",
      {Field("value", &ConstantSettings::value, "", "the output; its length sets the width")});
  return table;
}

}  // namespace

Constant::Constant(const ConstantSettings& settings)
    : Block(Table().block_type()),
      value_(CheckNonEmpty(type(), ToEigen(Table().Check(settings).value), "value")) {
  DeclareOutput("y", static_cast<int>(value_.size()), "", Feedthrough::None());
}

BlockType Constant::Describe() {
  return DescribeBlock<Constant>(Table(), BlockCategory::kSources,
                                 "A fixed value, scalar or vector.", "y = value");
}

void Constant::CalcOutput(int, const Context&, VectorRef output) const { output = value_; }

}  // namespace blocksim
