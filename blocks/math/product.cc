#include "blocks/math/product.h"

#include "blocks/parameter_checks.h"

namespace blocksim {
namespace {

const ParameterTable<ProductSettings>& Table() {
  static const ParameterTable<ProductSettings> table(
      "Product",
      {Field("ops", &ProductSettings::ops, "", "one '*' or '/' per input, e.g. \"*/\" for u1 / u2"),
       Field("width", &ProductSettings::width, "", "the width of every input and of y")
           .Rule(PortWidth())});
  return table;
}

}  // namespace

Product::Product(const ProductSettings& settings)
    : Block(Table().block_type()),
      exponents_(ParseOperators(type(), Table().Check(settings).ops, '*', '/', "ops")) {
  for (size_t i = 0; i < exponents_.size(); ++i) {
    inputs_.push_back(DeclareInput("u" + std::to_string(i + 1), settings.width));
  }
  DeclareOutput("y", settings.width, "", Feedthrough::All());
}

BlockType Product::Describe() {
  return DescribeBlock<Product>(
      Table(), BlockCategory::kMath,
      "Multiplies and divides its inputs u1, u2, ... element by element, one per operator.",
      "y = u1^e_1 * ... * un^e_n, e_i = +1 for '*', -1 for '/'");
}

void Product::CalcOutput(int, const Context& context, VectorRef output) const {
  output.setOnes();
  for (size_t i = 0; i < exponents_.size(); ++i) {
    const auto u = context.input(inputs_[i]).array();
    if (exponents_[i] > 0) {
      output.array() *= u;
    } else {
      output.array() /= u;
    }
  }
}

}  // namespace blocksim
