#pragma once
// Relay: a two-level output with hysteresis.
//
//   on  once u >= on_point,  and stays on  while u > off_point
//   off once u <= off_point, and stays off while u < on_point
//   y = on_value when on, off_value when off
//
// Which side the relay is on is its memory, kept in its workspace (core/block.h) and changed
// only at major steps. One zero crossing watches the threshold that would switch it,
// g = u - on_point when off and g = u - off_point when on, so the engine lands a major step on
// each switch. Between off_point and on_point at the start the relay is off.
//
// Ports: input u (width 1) -> output y (width 1; no feedthrough: y is the held side, which
// changes only at a located crossing).

#include "blocks/workspace_block.h"
#include "core/block_type.h"

namespace blocksim {

// Requires off_point <= on_point.
struct RelaySettings {
  double on_point = 0.5;
  double off_point = -0.5;
  double on_value = 1;
  double off_value = 0;
};

class Relay final : public WorkspaceBlock {
 public:
  explicit Relay(const RelaySettings& settings);
  static BlockType Describe();

  void CalcOutput(int port, const Context& context, VectorRef output) const override;
  void CalcZeroCrossings(const Context& context, VectorRef functions) const override;
  bool AdvanceMajorStep(const Context& context) const override;

 private:
  RelaySettings settings_;
  int u_;
};

}  // namespace blocksim
