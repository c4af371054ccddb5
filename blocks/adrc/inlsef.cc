#include "blocks/adrc/inlsef.h"

#include <cmath>

#include "blocks/adrc/fal.h"

namespace blocksim {
namespace {

const ParameterTable<InlsefSettings>& Table() {
  using S = InlsefSettings;
  static const ParameterTable<S> table(
      "Inlsef",
      {Field("k11", &S::k11, "", "gain of e1 for large errors").Rule(NonNegative()).Required(),
       Field("k12", &S::k12, "", "extra gain of e1 near zero error (k11 + k12/2 at 0)")
           .Rule(NonNegative())
           .Required(),
       Field("k21", &S::k21, "", "gain of e2 for large errors").Rule(NonNegative()).Required(),
       Field("k22", &S::k22, "", "extra gain of e2 near zero error (k21 + k22/2 at 0)")
           .Rule(NonNegative())
           .Required(),
       Field("mu1", &S::mu1, "", "decay of the extra gain of e1 with e1^2")
           .Rule(NonNegative())
           .Required(),
       Field("mu2", &S::mu2, "", "decay of the extra gain of e2 with e2^2")
           .Rule(NonNegative())
           .Required(),
       Field("alpha1", &S::alpha1, "", "exponent of e1").Rule(Positive()).Required(),
       Field("alpha2", &S::alpha2, "", "exponent of e2").Rule(Positive()).Required()});
  return table;
}

// k(e) |e|^alpha sgn(e). For large mu e^2, exp overflows to inf and the fraction is 0, as it
// should be; it never becomes NaN.
double Term(double e, double k_large, double k_extra, double mu, double alpha) {
  return (k_large + k_extra / (1 + std::exp(mu * e * e))) * SignedPower(e, alpha);
}

}  // namespace

Inlsef::Inlsef(const InlsefSettings& settings)
    : StateErrorFeedback(Table().block_type()), s_(Table().Check(settings)) {}

double Inlsef::Law(double e1, double e2) const {
  return Term(e1, s_.k11, s_.k12, s_.mu1, s_.alpha1) + Term(e2, s_.k21, s_.k22, s_.mu2, s_.alpha2);
}

BlockType Inlsef::Describe() {
  // The paper's set for EADRC-NLESO (Section 6).
  return DescribeBlock<Inlsef>(
      Table(), BlockCategory::kAdrc,
      "improved nonlinear state error feedback: u0 from the errors z - xhat",
      "u0 = k1(e1) |e1|^alpha1 sgn(e1) + k2(e2) |e2|^alpha2 sgn(e2)\n"
      "k_i(e) = k_i1 + k_i2 / (1 + exp(mu_i e^2)),  e1 = z1 - xhat1,  e2 = z2 - xhat2",
      {{"k11", 1.95599},
       {"k12", 1.22208},
       {"k21", 0.50231},
       {"k22", 3.2652},
       {"mu1", 4.92537},
       {"mu2", 3.74434},
       {"alpha1", 0.693947},
       {"alpha2", 0.770208}});
}

}  // namespace blocksim
