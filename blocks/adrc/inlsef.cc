#include "blocks/adrc/inlsef.h"

#include <cmath>
#include <utility>

#include "blocks/adrc/fal.h"
#include "blocks/parameter_rules.h"

namespace blocksim {
namespace {

constexpr ParameterRules kRules("Inlsef");

InlsefSettings FromParameters(const Parameters& p) {
  return {p.GetNumber("k11"), p.GetNumber("k12"), p.GetNumber("k21"),    p.GetNumber("k22"),
          p.GetNumber("mu1"), p.GetNumber("mu2"), p.GetNumber("alpha1"), p.GetNumber("alpha2")};
}

InlsefSettings Checked(const InlsefSettings& s) {
  const std::pair<const char*, double> non_negative[] = {{"k11", s.k11}, {"k12", s.k12},
                                                         {"k21", s.k21}, {"k22", s.k22},
                                                         {"mu1", s.mu1}, {"mu2", s.mu2}};
  for (const auto& [name, value] : non_negative) kRules.NonNegative(name, value);
  kRules.Positive("alpha1", s.alpha1);
  kRules.Positive("alpha2", s.alpha2);
  return s;
}

// k(e) |e|^alpha sgn(e). For large mu e^2, exp overflows to inf and the fraction is 0, as it
// should be; it never becomes NaN.
double Term(double e, double k_large, double k_extra, double mu, double alpha) {
  return (k_large + k_extra / (1 + std::exp(mu * e * e))) * SignedPower(e, alpha);
}

}  // namespace

Inlsef::Inlsef(const InlsefSettings& settings)
    : StateErrorFeedback(kRules), s_(Checked(settings)) {}

Inlsef::Inlsef(const Parameters& parameters)
    : Inlsef(FromParameters(BlockRegistry::Complete(Describe(), parameters))) {}

double Inlsef::Law(double e1, double e2) const {
  return Term(e1, s_.k11, s_.k12, s_.mu1, s_.alpha1) + Term(e2, s_.k21, s_.k22, s_.mu2, s_.alpha2);
}

BlockType Inlsef::Describe() {
  const InlsefSettings d;
  return {"Inlsef",
          "adrc",
          "improved nonlinear state error feedback: u0 from the errors z - xhat",
          "u0 = k1(e1) |e1|^alpha1 sgn(e1) + k2(e2) |e2|^alpha2 sgn(e2)\n"
          "k_i(e) = k_i1 + k_i2 / (1 + exp(mu_i e^2)),  e1 = z1 - xhat1,  e2 = z2 - xhat2",
          {Number("k11", d.k11, "", "gain of e1 for large errors"),
           Number("k12", d.k12, "", "extra gain of e1 near zero error (k11 + k12/2 at 0)"),
           Number("k21", d.k21, "", "gain of e2 for large errors"),
           Number("k22", d.k22, "", "extra gain of e2 near zero error (k21 + k22/2 at 0)"),
           Number("mu1", d.mu1, "", "decay of the extra gain of e1 with e1^2"),
           Number("mu2", d.mu2, "", "decay of the extra gain of e2 with e2^2"),
           Number("alpha1", d.alpha1, "", "exponent of e1"),
           Number("alpha2", d.alpha2, "", "exponent of e2")},
          [](const Parameters& p) { return std::make_unique<Inlsef>(p); }};
}

}  // namespace blocksim
