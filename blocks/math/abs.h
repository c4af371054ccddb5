#pragma once
// Abs: the absolute value of its input, element by element.
//
//   y = |u|
//
// The sign applied is the held mode of the crossing g_i = u_i (element_sign.h), so the kink at
// u = 0 is located instead of stepped over.
//
// Ports: input u (width n) -> output y (width n; feedthrough from u).

#include "blocks/math/element_sign.h"
#include "core/block_type.h"

namespace blocksim {

struct AbsSettings {
  int width = 1;  // n
};

class Abs final : public ElementSignBlock {
 public:
  explicit Abs(const AbsSettings& settings);
  static BlockType Describe();

  void CalcOutput(int port, const Context& context, VectorRef output) const override;
};

}  // namespace blocksim
