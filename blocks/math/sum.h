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
#include "core/block_registry.h"

namespace blocksim {

class Sum final : public Block {
 public:
  // `signs` has one '+' or '-' per input, e.g. "+-" for u1 - u2.
  explicit Sum(const std::string& signs, int width = 1);
  // From parameters completed with their defaults (BlockRegistry::Make does that).
  explicit Sum(const Parameters& parameters);
  static BlockType Describe();

  void CalcOutput(int port, const Context& context, VectorRef output) const override;

 private:
  std::vector<double> signs_;
};

}  // namespace blocksim
