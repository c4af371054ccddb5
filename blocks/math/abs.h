#pragma once
// Abs: the absolute value of its input, element by element.
//
//   y = |u|
//
// Each element is a zero crossing g_i = u_i, and the sign applied is its mode (held since the
// start of the major step), so the kink at u = 0 is located instead of stepped over.
//
// Ports: input u (width n) -> output y (width n; feedthrough from u).

#include "core/block.h"
#include "core/block_type.h"

namespace blocksim {

struct AbsSettings {
  int width = 1;  // n
};

class Abs final : public Block {
 public:
  explicit Abs(const AbsSettings& settings);
  static BlockType Describe();

  void CalcOutput(int port, const Context& context, VectorRef output) const override;
  void CalcZeroCrossings(const Context& context, VectorRef functions) const override;

 private:
  int u_;
};

}  // namespace blocksim
