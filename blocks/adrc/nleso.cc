#include "blocks/adrc/nleso.h"

#include <cmath>

#include "blocks/adrc/fal.h"
#include "blocks/parameter_rules.h"

namespace blocksim {
namespace {

constexpr ParameterRules kRules("Nleso");

NlesoSettings FromParameters(const Parameters& p) {
  NlesoSettings s;
  static_cast<EsoSettings&>(s) = ExtendedStateObserver::CommonSettings(p);
  s.c = p.GetVector("c");
  s.K_alpha = p.GetNumber("K_alpha");
  s.alpha = p.GetNumber("alpha");
  s.K_beta = p.GetNumber("K_beta");
  s.beta_exponent = p.GetNumber("beta_exponent");
  return s;
}

}  // namespace

Nleso::Nleso(const NlesoSettings& s)
    : ExtendedStateObserver(kRules, s, &Nleso::BandwidthGain),
      w0_(kRules.Positive("w0", s.w0)),
      beta_c_(order() + 1),
      K_alpha_(kRules.NonNegative("K_alpha", s.K_alpha)),
      alpha_(kRules.Positive("alpha", s.alpha)),
      K_beta_(kRules.NonNegative("K_beta", s.K_beta)),
      beta_exponent_(kRules.NonNegative("beta_exponent", s.beta_exponent)) {
  kRules.Size("c", s.c.size(), order() + 1,
              "order + 1 = " + std::to_string(order() + 1) +
                  " weights; the default is the paper's, for order 2");
  for (int i = 0; i <= order(); ++i) beta_c_[i] = beta()[i] * kRules.Positive("c", s.c[i]);
}

Nleso::Nleso(const Parameters& parameters)
    : Nleso(FromParameters(BlockRegistry::Complete(Describe(), parameters))) {}

double Nleso::BandwidthGain(int n, int i, double w0) {
  return Binomial(n + 1, i) * std::pow(w0, i - 1);
}

double Nleso::G(double x) const {
  return K_alpha_ * SignedPower(x, alpha_) + K_beta_ * std::pow(std::abs(x), beta_exponent_) * x;
}

void Nleso::Injection(double e, VectorRef injection) const { injection = beta_c_ * G(w0_ * e); }

BlockType Nleso::Describe() {
  const NlesoSettings d;
  std::vector<ParameterSpec> specs = CommonSpecs("C(n+1, i) w0^(i-1), eq. (10)");
  specs.push_back(Vector("c", d.c, "", "weights c_1..c_n+1 of g_i, decreasing (eq. 11)"));
  specs.push_back(Number("K_alpha", d.K_alpha, "", "gain of the |x|^alpha sgn(x) term"));
  specs.push_back(
      Number("alpha", d.alpha, "", "exponent of the K_alpha term (below 1 in the paper)"));
  specs.push_back(Number("K_beta", d.K_beta, "", "gain of the |x|^beta x term"));
  specs.push_back(Number("beta_exponent", d.beta_exponent, "",
                         "the exponent beta of the K_beta term (eq. 11)"));
  return {"Nleso",
          "adrc",
          "the paper's nonlinear extended state observer of order n, with saturation-like g_i",
          "xhat_i' = xhat_{i+1} + beta_i g_i(w0 e),  i < n,  e = y - xhat1   (10), (36)\n"
          "xhat_n' = xhat_{n+1} + b0 u + beta_n g_n(w0 e)\n"
          "xhat_{n+1}' = beta_{n+1} g_{n+1}(w0 e)\n"
          "g_i(x) = c_i (K_alpha |x|^alpha sgn(x) + K_beta |x|^beta x)   (11)\n"
          "beta_i = C(n+1, i) w0^(i-1) unless given",
          std::move(specs),
          [](const Parameters& p) { return std::make_unique<Nleso>(p); }};
}

}  // namespace blocksim
