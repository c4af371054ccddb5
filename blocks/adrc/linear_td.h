#pragma once
// LinearTd: linear second-order tracking differentiator,
//
//   z1' = z2
//   z2' = -sigma^2 (z1 - r) - 2 zeta sigma z2
//
// a critically damped (zeta = 1) or underdamped tracking filter with natural frequency sigma.
// With zeta = 0.5 it is the linear limit of Sond (Sond with a = 0), the alternative against
// which the paper's SOND reconstruction is judged.
//
// Ports: input r; outputs z1 and z2 from the state only (see tracking_differentiator.h).

#include <vector>

#include "blocks/adrc/tracking_differentiator.h"
#include "core/block_registry.h"

namespace blocksim {

struct LinearTdSettings {
  double sigma = 26.5;  // natural frequency [rad/s]
  double zeta = 0.5;    // damping ratio
  std::vector<double> z0 = {0, 0};
};

class LinearTd final : public TrackingDifferentiator {
 public:
  explicit LinearTd(const LinearTdSettings& settings);
  explicit LinearTd(const Parameters& parameters);
  static BlockType Describe();

  double Acceleration(double error, double z2) const override;

 private:
  double sigma_, zeta_;
};

}  // namespace blocksim
