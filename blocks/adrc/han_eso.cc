#include "blocks/adrc/han_eso.h"

#include <cmath>

#include "blocks/adrc/fal.h"
#include "blocks/adrc/leso.h"
#include "blocks/parameter_checks.h"

namespace blocksim {
namespace {

const ParameterTable<HanEsoSettings>& Table() {
  static const ParameterTable<HanEsoSettings> table("HanEso", [] {
    auto fields = EsoFields<HanEsoSettings>("C(n+1, i) w0^i, as Leso");
    fields.push_back(Field("alpha", &HanEsoSettings::alpha, "",
                           "fal exponents alpha_1..alpha_n+1; empty: 1/2^(i-1)")
                         .Rule(Positive()));
    fields.push_back(
        Field("delta", &HanEsoSettings::delta, "", "width of fal's linear part; 0: none")
            .Rule(NonNegative())
            .Required());
    return fields;
  }());
  return table;
}

}  // namespace

HanEso::HanEso(const HanEsoSettings& s)
    : ExtendedStateObserver(Table().block_type(), Table().Check(s), &Leso::BandwidthGain),
      alpha_(order() + 1),
      delta_(s.delta) {
  if (s.alpha.empty()) {
    for (int i = 0; i <= order(); ++i) alpha_[i] = std::ldexp(1.0, -i);
  } else {
    CheckSize(type(), "alpha", s.alpha.size(), order() + 1,
              "order + 1 = " + std::to_string(order() + 1) + " exponents");
    alpha_ = ToEigen(s.alpha);
  }
}

void HanEso::Injection(double e, VectorRef injection) const {
  for (int i = 0; i <= order(); ++i) injection[i] = beta()[i] * Fal(e, alpha_[i], delta_);
}

BlockType HanEso::Describe() {
  return DescribeBlock<HanEso>(
      Table(), BlockCategory::kAdrc, "Han's nonlinear extended state observer of order n, with fal",
      "xhat_i' = xhat_{i+1} + beta_i fal(e, alpha_i, delta),  i < n,  e = y - xhat1\n"
      "xhat_n' = xhat_{n+1} + b0 u + beta_n fal(e, alpha_n, delta)\n"
      "xhat_{n+1}' = beta_{n+1} fal(e, alpha_{n+1}, delta),  fal from eq. (6)",
      {{"w0", 35.0}, {"b0", 1.75512}, {"delta", 0.01}});
}

}  // namespace blocksim
