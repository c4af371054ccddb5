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

#include <limits>
#include <vector>

#include "blocks/adrc/tracking_differentiator.h"
#include "core/block_type.h"

namespace blocksim {

// sigma and zeta have no neutral values: both are required.
struct LinearTdSettings {
  double sigma = std::numeric_limits<double>::quiet_NaN();  // natural frequency [rad/s]
  double zeta = std::numeric_limits<double>::quiet_NaN();   // damping ratio
  std::vector<double> z0 = {0, 0};
};

class LinearTd final : public TrackingDifferentiator {
 public:
  explicit LinearTd(const LinearTdSettings& settings);
  static BlockType Describe();

  double Acceleration(double error, double z2) const override;

 private:
  LinearTdSettings settings_;
};

}  // namespace blocksim
