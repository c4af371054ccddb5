#pragma once
// Pulse: a rectangular wave (a square wave at duty 0.5).
//
//   rising edges at  r_k = delay + k period,  falling edges at  r_k + duty period  (k >= 0)
//   y = amplitude + bias from each rising edge to the next falling one, bias otherwise
//
// The edges are time events, so major steps land on every one. The level is held in the
// block's workspace and changes only at a major step (on the edge itself), so a solver stage
// evaluated at a step's end, on the coming edge, still sees the level of the step.
//
// Ports: output y (width 1).

#include "blocks/workspace_block.h"
#include "core/block_type.h"

namespace blocksim {

struct PulseSettings {
  double amplitude = 1;
  double bias = 0;
  double period = 1;  // [s]
  double duty = 0.5;  // the fraction of the period at amplitude + bias, in (0, 1)
  double delay = 0;   // [s] the first rising edge
};

class Pulse final : public WorkspaceBlock {
 public:
  explicit Pulse(const PulseSettings& settings);
  static BlockType Describe();

  void CalcOutput(int port, const Context& context, VectorRef output) const override;
  double NextTimeEvent(double time) const override;
  bool AdvanceMajorStep(const Context& context) const override;

 private:
  // Edge j: rising for even j, falling for odd j.
  double Edge(long j) const;
  // The number of edges at or before `time`.
  long EdgesUntil(double time) const;

  PulseSettings settings_;
};

}  // namespace blocksim
