#pragma once
// DiscreteNleso: the paper's nonlinear extended state observer (nleso.h, eqs. (10), (11)) as a
// controller sampled every T seconds runs it: the DiscreteLeso's prediction and gains, with the
// Nleso's nonlinear injection in place of the linear error (discrete_eso.h):
//
//   xbar[k]   = Ad xhat[k-1] + Bd u[k-1]
//   xhat_i[k] = xbar_i[k] + L_i c_i g(w0 e[k]) / w0,   e[k] = y[k] - xbar_1[k]
//   g(x)      = K_alpha |x|^alpha sgn(x) + K_beta |x|^beta x
//
// L is the DiscreteLeso's gain for the Nleso's linear counterpart, the Leso with gains
// w0 beta_i (C(n+1, i) w0^i under the bandwidth rule), so with alpha = 1, K_beta = 0 and
// c_i K_alpha = 1 this is the DiscreteLeso, and as T -> 0 it is the forward-Euler step of the
// Nleso (L_i -> w0 beta_i T). What the sampling costs it in the paper's loop, against the
// DiscreteLeso: docs/reproduction.md.
//
// Ports: inputs y, u; output xhat (width n + 1) from the discrete state only.

#include "blocks/adrc/discrete_eso.h"
#include "blocks/adrc/nleso.h"
#include "blocks/discrete/sample_time_settings.h"
#include "core/block_type.h"

namespace blocksim {

struct DiscreteNlesoSettings : NlesoSettings, SampleTimeSettings {};

class DiscreteNleso final : public DiscreteEso {
 public:
  explicit DiscreteNleso(const DiscreteNlesoSettings& settings);
  static BlockType Describe();
};

}  // namespace blocksim
