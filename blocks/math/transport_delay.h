#pragma once
// TransportDelay: its input, delayed by a fixed time or by a second input.
//
//   y(t) = initial                 for t < start + delay
//   y(t) = u(t - delay)            otherwise
//
// With delay_from = input the delay is the input d, clipped to [0, max_delay], read at t:
// delay = min(max(d(t), 0), max_delay) above (a variable transport delay).
//
// The block keeps the input's history in its workspace (core/block.h): a pair (t_k, u(t_k)) at
// every major step, dropped once older than max_delay. u(t - delay) is interpolated linearly
// between the recorded pairs, so the error is at most h^2/8 |u''| for major steps of length h,
// whichever solver takes them; a time past the last pair (a delay shorter than the step) reads
// the last recorded value. The history changes only at major steps, never at trial points.
// The switch from `initial` to the delayed input is a zero crossing, g = t - delay - start, and
// y follows its mode, so the jump is located rather than stepped over.
//
// Ports: input u (width 1), with delay_from = input d (width 1, s) -> output y (width 1;
// feedthrough from d only: of u, y reads only the history).

#include <string>

#include "blocks/workspace_block.h"
#include "core/block_type.h"

namespace blocksim {

// Requires 0 < delay <= max_delay.
struct TransportDelaySettings {
  double delay = 1;      // [s]
  double initial = 0;    // y before the first input has come through
  double max_delay = 0;  // [s] how much history to keep, the bound of d; 0 for delay itself
  std::string delay_from = "parameter";  // "parameter" (delay) or "input" (d)
};

class TransportDelay final : public WorkspaceBlock {
 public:
  explicit TransportDelay(const TransportDelaySettings& settings);
  static BlockType Describe();

  void CalcOutput(int port, const Context& context, VectorRef output) const override;
  void CalcZeroCrossings(const Context& context, VectorRef functions) const override;
  bool AdvanceMajorStep(const Context& context) const override;

 private:
  // The delay at the context's time.
  double Delay(const Context& context) const;

  TransportDelaySettings settings_;
  int u_;
  int d_ = -1;
};

}  // namespace blocksim
