#pragma once
// Sign: the signum of its input, element by element, with sgn(0) = 0.
//
//   y = sgn(u) = +1 if u > 0, 0 if u = 0, -1 if u < 0
//
// Each element is a zero crossing g_i = u_i, and the output is its mode (the sign of g_i held
// since the start of the major step), so a solver step never straddles a jump.
//
// Ports: input u (width n, any unit) -> output y (width n, any unit; feedthrough from u).

#include "core/block.h"
#include "core/block_type.h"

namespace blocksim {

struct SignSettings {
  int width = 1;  // n
};

class Sign final : public Block {
 public:
  explicit Sign(const SignSettings& settings);
  static BlockType Describe();

  void CalcOutput(int port, const Context& context, VectorRef output) const override;
  void CalcZeroCrossings(const Context& context, VectorRef functions) const override;

 private:
  int u_;
};

}  // namespace blocksim
