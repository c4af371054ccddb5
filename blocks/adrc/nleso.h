#pragma once
// Nleso: the paper's nonlinear extended state observer of order n, eqs. (10), (11) and, for
// n = 2, (36):
//
//   xhat_i'     = xhat_{i+1} + beta_i g_i(w0 e)             i = 1 .. n - 1
//   xhat_n'     = xhat_{n+1} + b0 u + beta_n g_n(w0 e)
//   xhat_{n+1}' = beta_{n+1} g_{n+1}(w0 e)
//   g_i(x)      = c_i (K_alpha |x|^alpha sgn(x) + K_beta |x|^beta x)
//   e = y - xhat1,   beta_i = a_i w0^(i - 1),   a_i = C(n + 1, i)
//
// g_i is odd with g_i(0) = 0 and continuous (|x|^alpha sgn(x) has an infinite slope at 0 for
// alpha < 1 but no jump), so the observer needs no zero crossing. With alpha = 1, K_beta = 0 and
// c_i K_alpha = 1 it is the Leso with beta_i = a_i w0^i. The exponent beta is the parameter
// beta_exponent here, since beta names the gains. The paper's set (Section 6: n = 2, w0 = 35,
// c = (0.5, 0.125, 0.0625), K_alpha = 0.99927 (printed "K_it"), alpha = 0.301361, K_beta = 0.38,
// beta = 0.305151) is in models/eadrc_nleso.xml; the library has no defaults for the shape of g.
//
// Ports: inputs y, u; output xhat (width n + 1) from the state only (extended_state_observer.h).

#include <vector>

#include "blocks/adrc/extended_state_observer.h"
#include "core/block_type.h"

namespace blocksim {

struct NlesoSettings : EsoSettings {
  std::vector<double> c = {};  // c_1 .. c_{n+1}
  double K_alpha = std::numeric_limits<double>::quiet_NaN();
  double alpha = std::numeric_limits<double>::quiet_NaN();
  double K_beta = 0;
  double beta_exponent = 0;
};

// The fields of the Nleso's table, for a settings struct derived from NlesoSettings (Nleso's and
// DiscreteNleso's).
template <class Settings>
std::vector<ParameterField<Settings>> NlesoFields() {
  using S = NlesoSettings;
  auto fields = EsoFields<Settings>("C(n+1, i) w0^(i-1), eq. (10)");
  fields.push_back(Field<Settings>("c", &S::c, "", "weights c_1..c_n+1 of g_i, decreasing (eq. 11)")
                       .Rule(Positive())
                       .Required());
  fields.push_back(Field<Settings>("K_alpha", &S::K_alpha, "", "gain of the |x|^alpha sgn(x) term")
                       .Rule(NonNegative())
                       .Required());
  fields.push_back(
      Field<Settings>("alpha", &S::alpha, "", "exponent of the K_alpha term (below 1 in the paper)")
          .Rule(Positive())
          .Required());
  fields.push_back(
      Field<Settings>("K_beta", &S::K_beta, "", "gain of the |x|^beta x term").Rule(NonNegative()));
  fields.push_back(Field<Settings>("beta_exponent", &S::beta_exponent, "",
                                   "the exponent beta of the K_beta term (eq. 11)")
                       .Rule(NonNegative()));
  return fields;
}

class Nleso final : public ExtendedStateObserver {
 public:
  explicit Nleso(const NlesoSettings& settings);
  // The same observer inside another block type (DiscreteNleso), whose errors name that type;
  // `settings` must obey this block's table (that type's table repeats its fields).
  Nleso(const NlesoSettings& settings, const std::string& block_type);
  static BlockType Describe();

  // beta_i = C(n + 1, i) w0^(i - 1), eq. (10).
  static double BandwidthGain(int n, int i, double w0);

  // g(x) / c_i = K_alpha |x|^alpha sgn(x) + K_beta |x|^beta x, eq. (11) without its c_i.
  double G(double x) const;

  void Injection(double e, VectorRef injection) const override;

 private:
  NlesoSettings settings_;
  Eigen::VectorXd beta_c_;  // beta_i c_i
};

}  // namespace blocksim
