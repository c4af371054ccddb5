#include "blocks/adrc/han_eso.h"

#include <cmath>

#include "blocks/adrc/fal.h"
#include "blocks/adrc/leso.h"
#include "blocks/parameter_rules.h"

namespace blocksim {
namespace {

constexpr ParameterRules kRules("HanEso");

HanEsoSettings FromParameters(const Parameters& p) {
  HanEsoSettings s;
  static_cast<EsoSettings&>(s) = ExtendedStateObserver::CommonSettings(p);
  s.alpha = p.GetVector("alpha");
  s.delta = p.GetNumber("delta");
  return s;
}

}  // namespace

HanEso::HanEso(const HanEsoSettings& s)
    : ExtendedStateObserver(kRules, s, &Leso::BandwidthGain),
      alpha_(order() + 1),
      delta_(kRules.NonNegative("delta", s.delta)) {
  if (s.alpha.empty()) {
    for (int i = 0; i <= order(); ++i) alpha_[i] = std::ldexp(1.0, -i);
  } else {
    kRules.Size("alpha", s.alpha.size(), order() + 1,
                "order + 1 = " + std::to_string(order() + 1) + " exponents");
    for (int i = 0; i <= order(); ++i) alpha_[i] = kRules.Positive("alpha", s.alpha[i]);
  }
}

HanEso::HanEso(const Parameters& parameters)
    : HanEso(FromParameters(BlockRegistry::Complete(Describe(), parameters))) {}

void HanEso::Injection(double e, VectorRef injection) const {
  for (int i = 0; i <= order(); ++i) injection[i] = beta()[i] * Fal(e, alpha_[i], delta_);
}

BlockType HanEso::Describe() {
  const HanEsoSettings d;
  std::vector<ParameterSpec> specs = CommonSpecs("C(n+1, i) w0^i, as Leso");
  specs.push_back(
      Vector("alpha", d.alpha, "", "fal exponents alpha_1..alpha_n+1; empty: 1/2^(i-1)"));
  specs.push_back(Number("delta", d.delta, "", "width of fal's linear part; 0: none"));
  return {"HanEso",
          "adrc",
          "Han's nonlinear extended state observer of order n, with fal",
          "xhat_i' = xhat_{i+1} + beta_i fal(e, alpha_i, delta),  i < n,  e = y - xhat1\n"
          "xhat_n' = xhat_{n+1} + b0 u + beta_n fal(e, alpha_n, delta)\n"
          "xhat_{n+1}' = beta_{n+1} fal(e, alpha_{n+1}, delta),  fal from eq. (6)",
          std::move(specs),
          [](const Parameters& p) { return std::make_unique<HanEso>(p); }};
}

}  // namespace blocksim
