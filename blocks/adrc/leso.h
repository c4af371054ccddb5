#pragma once
// Leso: linear extended state observer of order n, the paper's eq. (4):
//
//   xhat_i'     = xhat_{i+1} + beta_i (y - xhat1)             i = 1 .. n - 1
//   xhat_n'     = xhat_{n+1} + b0 u + beta_n (y - xhat1)
//   xhat_{n+1}' = beta_{n+1} (y - xhat1)
//
// With the bandwidth parametrization beta_i = C(n + 1, i) w0^i the estimation error obeys
// e' = (A - beta C) e, whose characteristic polynomial s^(n+1) + beta_1 s^n + ... + beta_{n+1}
// is (s + w0)^(n + 1): every pole at -w0. The paper's LESO is n = 2, w0 = 35, giving
// beta = (105, 3675, 42875) (Section 6), in models/eadrc_leso.xml.
//
// Ports: inputs y, u; output xhat (width n + 1) from the state only (extended_state_observer.h).

#include "blocks/adrc/extended_state_observer.h"
#include "core/block_type.h"

namespace blocksim {

using LesoSettings = EsoSettings;

class Leso final : public ExtendedStateObserver {
 public:
  explicit Leso(const LesoSettings& settings);
  // The same observer inside another block type (DiscreteLeso), whose errors name that type;
  // `settings` must obey this block's table (that type's table repeats its fields).
  Leso(const LesoSettings& settings, const std::string& block_type);
  static BlockType Describe();

  // beta_i = C(n + 1, i) w0^i.
  static double BandwidthGain(int n, int i, double w0);
  // The gain rule as a parameter's help states it.
  static constexpr const char* kGainRule = "C(n+1, i) w0^i (all poles at -w0)";

  void Injection(double e, VectorRef injection) const override;
};

}  // namespace blocksim
