#pragma once
// Inlsef: improved nonlinear state error feedback, the paper's feedback law (Section 5, its
// ref. [44]) with the integral part u_int = 0 as the paper uses it:
//
//   u0 = k1(e1) |e1|^alpha1 sgn(e1) + k2(e2) |e2|^alpha2 sgn(e2)
//   k_i(e) = k_i1 + k_i2 / (1 + exp(mu_i e^2))
//   e1 = z1 - xhat1,   e2 = z2 - xhat2
//
// The gain k_i falls from k_i1 + k_i2 / 2 at e = 0 to k_i1 for large errors. The terms
// |e|^alpha sgn(e) are continuous for alpha > 0 (at e = 0 the slope is infinite, the value does
// not jump), so the law needs no zero crossing. The paper tunes one set per observer
// (Section 6), in models/eadrc_nleso.xml (k11 = 1.95599, k12 = 1.22208, k21 = 0.50231,
// k22 = 3.2652, mu1 = 4.92537, mu2 = 3.74434, alpha1 = 0.693947, alpha2 = 0.770208) and
// models/eadrc_leso.xml (k11 = 1.76353, k12 = 0.719549, k21 = 0.762186, k22 = 3.04664,
// mu1 = 8.69763, mu2 = 2.35869, alpha1 = 0.688673, alpha2 = 0.644945); the library has no
// defaults for them.
//
// Ports: inputs z1, z2, xhat (width 3); output u0 (see state_error_feedback.h).

#include <limits>

#include "blocks/adrc/state_error_feedback.h"
#include "core/block_type.h"

namespace blocksim {

// Every parameter is required: the NaNs are placeholders.
struct InlsefSettings {
  double k11 = std::numeric_limits<double>::quiet_NaN();     // gain of e1 for large errors
  double k12 = std::numeric_limits<double>::quiet_NaN();     // extra gain of e1 (k11 + k12/2 at 0)
  double k21 = std::numeric_limits<double>::quiet_NaN();     // gain of e2 for large errors
  double k22 = std::numeric_limits<double>::quiet_NaN();     // extra gain of e2 (k21 + k22/2 at 0)
  double mu1 = std::numeric_limits<double>::quiet_NaN();     // decay of the extra gain with e1^2
  double mu2 = std::numeric_limits<double>::quiet_NaN();     // decay of the extra gain with e2^2
  double alpha1 = std::numeric_limits<double>::quiet_NaN();  // exponent of e1
  double alpha2 = std::numeric_limits<double>::quiet_NaN();  // exponent of e2
};

class Inlsef final : public StateErrorFeedback {
 public:
  explicit Inlsef(const InlsefSettings& settings);
  static BlockType Describe();

  double Law(double e1, double e2) const override;

 private:
  InlsefSettings s_;
};

}  // namespace blocksim
