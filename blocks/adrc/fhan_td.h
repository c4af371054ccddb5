#pragma once
// FhanTd: Han's time-optimal tracking differentiator, in continuous time,
//
//   z1' = z2
//   z2' = fhan(z1 - r, z2, r0, h0)
//
// with fhan from fhan.h: z1 reaches a step in r in about the least time an acceleration bounded
// by r0 allows, without overshoot, and h0 (the filter factor, the sampling period fhan is
// designed for) sets how softly it lands. Han's discrete form updates the state with step h and
// uses h0 >= h; integrated by an ODE solver, h0 is simply the width of the linear zone near the
// target.
//
// Ports: input r; outputs z1 and z2 from the state only (see tracking_differentiator.h).

#include <limits>
#include <vector>

#include "blocks/adrc/tracking_differentiator.h"
#include "core/block_type.h"

namespace blocksim {

// r0 and h0 have no neutral values: both are required.
struct FhanTdSettings {
  double r0 = std::numeric_limits<double>::quiet_NaN();  // acceleration bound [unit of r / s^2]
  double h0 = std::numeric_limits<double>::quiet_NaN();  // filter factor [s]
  std::vector<double> z0 = {0, 0};
};

class FhanTd final : public TrackingDifferentiator {
 public:
  explicit FhanTd(const FhanTdSettings& settings);
  static BlockType Describe();

  double Acceleration(double error, double z2) const override;

 private:
  FhanTdSettings settings_;
};

}  // namespace blocksim
