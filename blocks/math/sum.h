#pragma once
// Sum: adds and subtracts its inputs, one input per sign.
//
//   y = s_1 * u1 + s_2 * u2 + ... + s_n * un,   s_i = +1 or -1 from the i-th character of signs
//
// Ports: inputs u1 ... un (width w, any unit) -> output y (width w, any unit; feedthrough from
// every input).

#include <string>
#include <vector>

#include "core/block.h"
#include "core/block_type.h"

namespace blocksim {

struct SumSettings {
  std::string signs = "++";  // one '+' or '-' per input, e.g. "+-" for u1 - u2
  int width = 1;             // w
};

class Sum final : public Block {
 public:
  explicit Sum(const SumSettings& settings);
  static BlockType Describe();

  void CalcOutput(int port, const Context& context, VectorRef output) const override;

 private:
  std::vector<double> signs_;
  std::vector<int> inputs_;  // u_i, which signs_[i] multiplies
};

}  // namespace blocksim
