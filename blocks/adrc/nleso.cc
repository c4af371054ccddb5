#include "blocks/adrc/nleso.h"

#include <cmath>

#include "blocks/adrc/fal.h"
#include "blocks/parameter_checks.h"
#include "core/base/numbers.h"

namespace blocksim {
namespace {

const ParameterTable<NlesoSettings>& Table() {
  static const ParameterTable<NlesoSettings> table("Nleso", NlesoFields<NlesoSettings>());
  return table;
}

}  // namespace

Nleso::Nleso(const NlesoSettings& s) : Nleso(s, Table().block_type()) {}

Nleso::Nleso(const NlesoSettings& s, const std::string& block_type)
    : ExtendedStateObserver(block_type, Table().Check(s), &Nleso::BandwidthGain),
      settings_(s),
      beta_c_(order() + 1) {
  if (!(s.w0 > 0)) {
    FailParameter(type(), "w0",
                  "must be positive (g_i is evaluated at w0 e), got " + FormatNumber(s.w0));
  }
  CheckSize(type(), "c", s.c.size(), order() + 1,
            "order + 1 = " + std::to_string(order() + 1) + " weights");
  for (int i = 0; i <= order(); ++i) beta_c_[i] = beta()[i] * s.c[i];
}

double Nleso::BandwidthGain(int n, int i, double w0) {
  return Binomial(n + 1, i) * std::pow(w0, i - 1);
}

double Nleso::G(double x) const {
  return settings_.K_alpha * SignedPower(x, settings_.alpha) +
         settings_.K_beta * std::pow(std::abs(x), settings_.beta_exponent) * x;
}

void Nleso::Injection(double e, VectorRef injection) const {
  injection = beta_c_ * G(settings_.w0 * e);
}

BlockType Nleso::Describe() {
  return DescribeBlock<Nleso>(
      Table(), BlockCategory::kAdrc,
      "the paper's nonlinear extended state observer of order n, with saturation-like g_i",
      "xhat_i' = xhat_{i+1} + beta_i g_i(w0 e),  i < n,  e = y - xhat1   (10), (36)\n"
      "xhat_n' = xhat_{n+1} + b0 u + beta_n g_n(w0 e)\n"
      "xhat_{n+1}' = beta_{n+1} g_{n+1}(w0 e)\n"
      "g_i(x) = c_i (K_alpha |x|^alpha sgn(x) + K_beta |x|^beta x)   (11)\n"
      "beta_i = C(n+1, i) w0^(i-1) unless given",
      {{"w0", 35.0},
       {"b0", 1.75512},
       {"c", std::vector<double>{0.5, 0.125, 0.0625}},
       {"K_alpha", 0.99927},
       {"alpha", 0.301361}});
}

}  // namespace blocksim
