#include "blocks/sources/constant.h"

#include "blocks/parameter_checks.h"

namespace blocksim {
namespace {

constexpr char kType[] = "Constant";

}  // namespace

Constant::Constant(Eigen::VectorXd value)
    : Block(kType), value_(CheckNonEmpty(kType, std::move(value), "value")) {
  DeclareOutput("y", static_cast<int>(value_.size()), "", Feedthrough::None());
}

Constant::Constant(const Parameters& parameters)
    : Constant(ToEigen(parameters.GetVector("value"))) {}

BlockType Constant::Describe() {
  return {kType,
          "sources",
          "A fixed value, scalar or vector.",
          "y = value",
          {Vector("value", std::vector<double>{1}, "", "the output; its length sets the width")},
          [](const Parameters& p) { return std::make_unique<Constant>(p); }};
}

void Constant::CalcOutput(int, const Context&, VectorRef output) const { output = value_; }

}  // namespace blocksim
