#pragma once
// Nlsef: Han's classic nonlinear state error feedback,
//
//   u0 = beta1 fal(e1, alpha1, delta) + beta2 fal(e2, alpha2, delta)
//   e1 = z1 - xhat1,   e2 = z2 - xhat2
//
// with fal from eq. (6) (fal.h). Han's customary exponents are 0 < alpha1 < 1 < alpha2; the
// default gains equal the paper's INLSEF gains at zero error, rounded. fal is continuous, so the
// law needs no zero crossing.
//
// Ports: inputs z1, z2, xhat (width 3); output u0 (see state_error_feedback.h).

#include "blocks/adrc/state_error_feedback.h"
#include "core/block_registry.h"

namespace blocksim {

struct NlsefSettings {
  double beta1 = 2.5, beta2 = 2;       // gains of e1 and e2
  double alpha1 = 0.75, alpha2 = 1.5;  // fal exponents
  double delta = 0.01;                 // width of fal's linear part
};

class Nlsef final : public StateErrorFeedback {
 public:
  explicit Nlsef(const NlsefSettings& settings);
  explicit Nlsef(const Parameters& parameters);
  static BlockType Describe();

  double Law(double e1, double e2) const override;

 private:
  NlsefSettings s_;
};

}  // namespace blocksim
