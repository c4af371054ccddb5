#pragma once
// The shape Abs and Sign share: input u (width n) -> output y (width n; feedthrough from u), and
// one zero crossing per element, g_i = u_i. Each output element follows the mode of its crossing
// (the sign of u_i held since the start of the major step), so the kink or jump at u_i = 0 is
// located instead of stepped over.

#include <string>

#include "core/block.h"

namespace blocksim {

class ElementSignBlock : public Block {
 public:
  void CalcZeroCrossings(const Context& context, VectorRef functions) const final;

 protected:
  ElementSignBlock(std::string type, int width);

  // The held sign of element `i`: -1, 0 or +1.
  static double HeldSign(const Context& context, Eigen::Index i) {
    return context.mode(static_cast<int>(i));
  }

  int u_;
};

}  // namespace blocksim
