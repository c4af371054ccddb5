#pragma once
// TransportDelay: its input, delayed by a fixed time.
//
//   y(t) = initial                 for t < start + delay
//   y(t) = u(t - delay)            otherwise
//
// The block keeps the input's history in its workspace (core/block.h): a pair (t_k, u(t_k)) at
// every major step, dropped once older than max_delay. u(t - delay) is interpolated linearly
// between the recorded pairs, so the error is at most h^2/8 |u''| for major steps of length h,
// whichever solver takes them; a time past the last pair (a delay shorter than the step) reads
// the last recorded value. The history changes only at major steps, never at trial points.
// The switch from `initial` to the delayed input is a zero crossing, g = t - delay - start, and
// y follows its
// mode, so the jump is located rather than stepped over.
//
// Ports: input u (width 1) -> output y (width 1; no feedthrough: y reads only the history).

#include "core/block.h"
#include "core/block_type.h"

namespace blocksim {

// Requires 0 < delay <= max_delay.
struct TransportDelaySettings {
  double delay = 1;      // [s]
  double initial = 0;    // y before the first input has come through
  double max_delay = 0;  // [s] how much history to keep; 0 for delay itself
};

class TransportDelay final : public Block {
 public:
  explicit TransportDelay(const TransportDelaySettings& settings);
  static BlockType Describe();

  void CalcOutput(int port, const Context& context, VectorRef output) const override;
  void CalcZeroCrossings(const Context& context, VectorRef functions) const override;
  std::unique_ptr<Workspace> MakeWorkspace() const override;
  bool AdvanceMajorStep(const Context& context) const override;

 private:
  TransportDelaySettings settings_;
  int u_;
};

}  // namespace blocksim
