#include "blocks/math/product.h"

#include "blocks/parameter_checks.h"

namespace blocksim {
namespace {

constexpr char kType[] = "Product";

}  // namespace

Product::Product(const std::string& ops, int width)
    : Block(kType), exponents_(ParseOperators(kType, ops, '*', '/', "ops")) {
  CheckWidth(kType, width);
  for (size_t i = 0; i < exponents_.size(); ++i) DeclareInput("u" + std::to_string(i + 1), width);
  DeclareOutput("y", width, "", Feedthrough::All());
}

Product::Product(const Parameters& parameters)
    : Product(parameters.GetText("ops"), parameters.GetInteger("width")) {}

BlockType Product::Describe() {
  return {kType,
          "math",
          "Multiplies and divides its inputs u1, u2, ... element by element, one per operator.",
          "y = u1^e_1 * ... * un^e_n, e_i = +1 for '*', -1 for '/'",
          {Text("ops", "**", "one '*' or '/' per input, e.g. \"*/\" for u1 / u2"),
           Integer("width", 1, "the width of every input and of y")},
          [](const Parameters& p) { return std::make_unique<Product>(p); }};
}

void Product::CalcOutput(int, const Context& context, VectorRef output) const {
  output.setOnes();
  for (size_t i = 0; i < exponents_.size(); ++i) {
    const auto u = context.input(static_cast<int>(i)).array();
    if (exponents_[i] > 0) {
      output.array() *= u;
    } else {
      output.array() /= u;
    }
  }
}

}  // namespace blocksim
