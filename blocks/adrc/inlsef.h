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
// not jump), so the law needs no zero crossing. The defaults are the paper's set for EADRC-NLESO;
// its set for EADRC-LESO is k11 = 1.76353, k12 = 0.719549, k21 = 0.762186, k22 = 3.04664,
// mu1 = 8.69763, mu2 = 2.35869, alpha1 = 0.688673, alpha2 = 0.644945 (Section 6).
//
// Ports: inputs z1, z2, xhat (width 3); output u0 (see state_error_feedback.h).

#include "blocks/adrc/state_error_feedback.h"
#include "core/block_registry.h"

namespace blocksim {

struct InlsefSettings {
  double k11 = 1.95599, k12 = 1.22208;  // gain of e1: k11 for large errors, k11 + k12/2 at 0
  double k21 = 0.50231, k22 = 3.2652;   // gain of e2
  double mu1 = 4.92537, mu2 = 3.74434;  // how fast the gains fall with the error
  double alpha1 = 0.693947, alpha2 = 0.770208;  // exponents
};

class Inlsef final : public StateErrorFeedback {
 public:
  explicit Inlsef(const InlsefSettings& settings);
  explicit Inlsef(const Parameters& parameters);
  static BlockType Describe();

  double Law(double e1, double e2) const override;

 private:
  InlsefSettings s_;
};

}  // namespace blocksim
