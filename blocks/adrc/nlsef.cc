#include "blocks/adrc/nlsef.h"

#include "blocks/adrc/fal.h"
#include "blocks/parameter_rules.h"

namespace blocksim {
namespace {

constexpr ParameterRules kRules("Nlsef");

NlsefSettings FromParameters(const Parameters& p) {
  return {p.GetNumber("beta1"), p.GetNumber("beta2"), p.GetNumber("alpha1"), p.GetNumber("alpha2"),
          p.GetNumber("delta")};
}

NlsefSettings Checked(const NlsefSettings& s) {
  kRules.NonNegative("beta1", s.beta1);
  kRules.NonNegative("beta2", s.beta2);
  kRules.Positive("alpha1", s.alpha1);
  kRules.Positive("alpha2", s.alpha2);
  kRules.NonNegative("delta", s.delta);
  return s;
}

}  // namespace

Nlsef::Nlsef(const NlsefSettings& settings) : StateErrorFeedback(kRules), s_(Checked(settings)) {}

Nlsef::Nlsef(const Parameters& parameters)
    : Nlsef(FromParameters(BlockRegistry::Complete(Describe(), parameters))) {}

double Nlsef::Law(double e1, double e2) const {
  return s_.beta1 * Fal(e1, s_.alpha1, s_.delta) + s_.beta2 * Fal(e2, s_.alpha2, s_.delta);
}

BlockType Nlsef::Describe() {
  const NlsefSettings d;
  return {"Nlsef",
          "adrc",
          "Han's nonlinear state error feedback with fal",
          "u0 = beta1 fal(e1, alpha1, delta) + beta2 fal(e2, alpha2, delta)\n"
          "e1 = z1 - xhat1,  e2 = z2 - xhat2,  fal from eq. (6)",
          {Number("beta1", d.beta1, "", "gain of e1"), Number("beta2", d.beta2, "", "gain of e2"),
           Number("alpha1", d.alpha1, "", "fal exponent of e1 (customarily below 1)"),
           Number("alpha2", d.alpha2, "", "fal exponent of e2 (customarily above 1)"),
           Number("delta", d.delta, "", "width of fal's linear part; 0: none")},
          [](const Parameters& p) { return std::make_unique<Nlsef>(p); }};
}

}  // namespace blocksim
