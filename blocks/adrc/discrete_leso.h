#pragma once
// DiscreteLeso: the linear extended state observer of order n (leso.h, the paper's eq. (4)) as a
// controller sampled every T seconds runs it, in the current-estimator form of its ZOH
// discretisation (discrete_eso.h):
//
//   xbar[k] = Ad xhat[k-1] + Bd u[k-1]
//   xhat[k] = xbar[k] + L (y[k] - xbar_1[k])
//
// The error dynamics e[k] = (I - L C) Ad e[k-1] have the Leso's error poles mapped by
// z = exp(s T): every eigenvalue at exp(-w0 T) under the bandwidth rule beta_i = C(n+1, i) w0^i.
// For n = 2: L = (1 - z0^3, 3/2 (1 - z0)^2 (1 + z0) / T, (1 - z0)^3 / T^2), z0 = exp(-w0 T).
//
// Ports: inputs y, u; output xhat (width n + 1) from the discrete state only.

#include "blocks/adrc/discrete_eso.h"
#include "blocks/adrc/leso.h"
#include "blocks/discrete/sample_time_settings.h"
#include "core/block_type.h"

namespace blocksim {

struct DiscreteLesoSettings : LesoSettings, SampleTimeSettings {};

class DiscreteLeso final : public DiscreteEso {
 public:
  explicit DiscreteLeso(const DiscreteLesoSettings& settings);
  static BlockType Describe();
};

}  // namespace blocksim
