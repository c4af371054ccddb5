#pragma once
// Nlsef: Han's classic nonlinear state error feedback,
//
//   u0 = beta1 fal(e1, alpha1, delta) + beta2 fal(e2, alpha2, delta)
//   e1 = z1 - xhat1,   e2 = z2 - xhat2
//
// with fal from eq. (6) (fal.h). Han's customary exponents are 0 < alpha1 < 1 < alpha2. The
// law has no neutral gains, so every parameter is required. fal is continuous, so the law needs
// no zero crossing.
//
// Ports: inputs z1, z2, xhat (width 3); output u0 (see state_error_feedback.h).

#include <limits>

#include "blocks/adrc/state_error_feedback.h"
#include "core/block_type.h"

namespace blocksim {

// Every parameter is required: the NaNs are placeholders.
struct NlsefSettings {
  double beta1 = std::numeric_limits<double>::quiet_NaN();   // gain of e1
  double beta2 = std::numeric_limits<double>::quiet_NaN();   // gain of e2
  double alpha1 = std::numeric_limits<double>::quiet_NaN();  // fal exponent of e1
  double alpha2 = std::numeric_limits<double>::quiet_NaN();  // fal exponent of e2
  double delta = std::numeric_limits<double>::quiet_NaN();   // width of fal's linear part
};

class Nlsef final : public StateErrorFeedback {
 public:
  explicit Nlsef(const NlsefSettings& settings);
  static BlockType Describe();

  double Law(double e1, double e2) const override;

 private:
  NlsefSettings s_;
};

}  // namespace blocksim
