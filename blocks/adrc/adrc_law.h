#pragma once
// AdrcLaw: the ADRC control law that cancels the estimated generalized disturbance, the paper's
// eq. (37). As printed (form "printed", the default, which fitted the paper's results best):
//
//   v = u0 - xhat_{n+1} / b0
//
// and in the textbook form (form "standard"), where u0 is also scaled by the input gain:
//
//   v = (u0 - xhat_{n+1}) / b0
//
// b0 is the observer's input gain, plant-specific, so it has no default.
//
// Ports: inputs u0 (from the state error feedback) and xhat (the observer's estimate, width
// n + 1; only its last element is used); output u, direct feedthrough of both.

#include <limits>
#include <string>

#include "core/block.h"
#include "core/block_type.h"

namespace blocksim {

struct AdrcLawSettings {
  int order = 2;                                         // n: xhat has n + 1 elements
  double b0 = std::numeric_limits<double>::quiet_NaN();  // the observer's input gain
  std::string form = "printed";                          // "printed" or "standard"
};

class AdrcLaw final : public Block {
 public:
  explicit AdrcLaw(const AdrcLawSettings& settings);
  static BlockType Describe();

  void CalcOutput(int port, const Context& context, VectorRef output) const override;

 private:
  AdrcLawSettings settings_;
  bool standard_;
  int feedback_;
  int estimate_;
};

}  // namespace blocksim
