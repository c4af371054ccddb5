#pragma once
// Product: multiplies and divides its inputs element by element, one input per operator.
//
//   y = u1^e_1 * u2^e_2 * ... * un^e_n,   e_i = +1 for '*', -1 for '/' (the i-th character of ops)
//
// A division by zero gives an infinite value, which the simulator reports with the block's name.
//
// Ports: inputs u1 ... un (width w, any unit) -> output y (width w, any unit; feedthrough from
// every input).

#include <string>
#include <vector>

#include "core/block.h"
#include "core/block_type.h"

namespace blocksim {

struct ProductSettings {
  std::string ops = "**";  // one '*' or '/' per input, e.g. "*/" for u1 / u2
  int width = 1;           // w
};

class Product final : public Block {
 public:
  explicit Product(const ProductSettings& settings);
  static BlockType Describe();

  void CalcOutput(int port, const Context& context, VectorRef output) const override;

 private:
  std::vector<double> exponents_;
  std::vector<int> inputs_;  // u_i, whose exponent is exponents_[i]
};

}  // namespace blocksim
