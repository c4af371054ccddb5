#pragma once
// Backlash: play in a gear train. The output stays put until the input has taken up the dead
// band, then moves with it.
//
//   y(t) = clamp(y_k, u(t) - deadband/2, u(t) + deadband/2)
//
// where y_k is the output at the last major step (initial at the start). y is continuous in u;
// it is exact while u turns around no more than once per major step, and otherwise misses at
// most the input's travel over one step (keep max-step below the input's turnaround times).
// y_k is the block's memory, kept in its workspace.
//
// Ports: input u (width 1) -> output y (width 1; feedthrough from u).

#include "blocks/workspace_block.h"
#include "core/block_type.h"

namespace blocksim {

struct BacklashSettings {
  double deadband = 1;  // the total play, u's unit
  double initial = 0;   // y at the start
};

class Backlash final : public WorkspaceBlock {
 public:
  explicit Backlash(const BacklashSettings& settings);
  static BlockType Describe();

  void CalcOutput(int port, const Context& context, VectorRef output) const override;
  bool AdvanceMajorStep(const Context& context) const override;

 private:
  double Engaged(const Context& context) const;

  BacklashSettings settings_;
  int u_;
};

}  // namespace blocksim
