#pragma once
// Switch: passes its first or its third input, as its control input meets a criterion.
//
//   y = u1   if u2 >= threshold   (criterion ">=")
//             u2 >  threshold   (criterion ">")
//             u2 != 0           (criterion "!=0"; threshold unused)
//   y = u3   otherwise
//
// The control is one zero crossing, g = u2 - threshold (g = u2 for "!=0"), and the branch is
// taken from its mode (held since the start of the major step), so a solver step never
// straddles the switch: the engine locates the crossing and switches there. A mode of 0 (u2 on
// the threshold) passes u1 for ">=", u3 for ">" and "!=0".
//
// Ports: inputs u1 (width n), u2 (width 1), u3 (width n) -> output y (width n; feedthrough from
// all three).

#include <string>

#include "core/block.h"
#include "core/block_type.h"

namespace blocksim {

struct SwitchSettings {
  std::string criterion = ">=";  // ">=", ">" or "!=0"
  double threshold = 0;
  int width = 1;  // n
};

class Switch final : public Block {
 public:
  explicit Switch(const SwitchSettings& settings);
  static BlockType Describe();

  void CalcOutput(int port, const Context& context, VectorRef output) const override;
  void CalcZeroCrossings(const Context& context, VectorRef functions) const override;

 private:
  SwitchSettings settings_;
  int u1_, u2_, u3_;
};

}  // namespace blocksim
