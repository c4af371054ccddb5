#pragma once
// Sign: the signum of its input, element by element, with sgn(0) = 0.
//
//   y = sgn(u) = +1 if u > 0, 0 if u = 0, -1 if u < 0
//
// The output is the held mode of the crossing g_i = u_i (blocks/math/element_sign.h), so a
// solver step never straddles a jump.
//
// Ports: input u (width n, any unit) -> output y (width n, any unit; feedthrough from u).

#include "blocks/math/element_sign.h"
#include "core/block_type.h"

namespace blocksim {

struct SignSettings {
  int width = 1;  // n
};

class Sign final : public ElementSignBlock {
 public:
  explicit Sign(const SignSettings& settings);
  static BlockType Describe();

  void CalcOutput(int port, const Context& context, VectorRef output) const override;
};

}  // namespace blocksim
