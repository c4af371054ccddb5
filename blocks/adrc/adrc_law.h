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
// Ports: inputs u0 (from the state error feedback) and xhat (the observer's estimate, width
// n + 1; only its last element is used); output u, direct feedthrough of both.

#include <string>

#include "blocks/plants/pmdc_constants.h"
#include "core/block.h"
#include "core/block_registry.h"

namespace blocksim {

struct AdrcLawSettings {
  int order = 2;                            // n: xhat has n + 1 elements
  double b0 = PmdcConstants{}.InputGain();  // the observer's input gain
  std::string form = "printed";             // "printed" or "standard"
};

class AdrcLaw final : public Block {
 public:
  static constexpr int kFeedback = 0;  // input u0
  static constexpr int kEstimate = 1;  // input xhat
  static constexpr int kControl = 0;   // output u

  explicit AdrcLaw(const AdrcLawSettings& settings);
  explicit AdrcLaw(const Parameters& parameters);
  static BlockType Describe();

  void CalcOutput(int port, const Context& context, VectorRef output) const override;

 private:
  int order_;
  double b0_;
  bool standard_;
};

}  // namespace blocksim
