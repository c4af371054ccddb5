#pragma once
// HanEso: Han's classic nonlinear extended state observer of order n, with fal (eq. (6)):
//
//   xhat_i'     = xhat_{i+1} + beta_i fal(e, alpha_i, delta)     i = 1 .. n - 1
//   xhat_n'     = xhat_{n+1} + b0 u + beta_n fal(e, alpha_n, delta)
//   xhat_{n+1}' = beta_{n+1} fal(e, alpha_{n+1}, delta)
//   e = y - xhat1
//
// Inside |e| <= delta, fal is linear with slope delta^(alpha_i - 1), so the observer is a Leso
// with gains beta_i delta^(alpha_i - 1) there. Without explicit gains they are the Leso's
// bandwidth gains C(n + 1, i) w0^i, and without explicit exponents Han's customary
// alpha_i = 1 / 2^(i - 1) (1, 0.5, 0.25 for n = 2). delta has no neutral value and is required.
// fal is continuous, so no zero crossing is needed.
//
// Ports: inputs y, u; output xhat (width n + 1) from the state only (extended_state_observer.h).

#include <limits>
#include <vector>

#include "blocks/adrc/extended_state_observer.h"
#include "core/block_type.h"

namespace blocksim {

struct HanEsoSettings : EsoSettings {
  std::vector<double> alpha = {};  // alpha_1 .. alpha_{n+1}; empty: 1 / 2^(i - 1)
  double delta = std::numeric_limits<double>::quiet_NaN();  // width of fal's linear part
};

class HanEso final : public ExtendedStateObserver {
 public:
  explicit HanEso(const HanEsoSettings& settings);
  static BlockType Describe();

 protected:
  void Injection(double e, VectorRef injection) const override;

 private:
  Eigen::VectorXd alpha_;
  double delta_;
};

}  // namespace blocksim
