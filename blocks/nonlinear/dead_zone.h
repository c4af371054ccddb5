#pragma once
// DeadZone: zero output inside [lower, upper], the input's excess outside it.
//
//   y = u - upper   if u > upper
//   y = u - lower   if u < lower
//   y = 0           otherwise
//
// The branch is the element's side of the band (band.h, as in Saturation), so the slope change
// is located rather than stepped over.
//
// Ports: input u (width n) -> output y (width n; feedthrough from u).

#include "blocks/nonlinear/band.h"
#include "core/block_type.h"

namespace blocksim {

// Requires lower < upper.
struct DeadZoneSettings {
  double lower = -0.5;
  double upper = 0.5;
  int width = 1;  // n
};

class DeadZone final : public BandBlock {
 public:
  explicit DeadZone(const DeadZoneSettings& settings);
  static BlockType Describe();

  void CalcOutput(int port, const Context& context, VectorRef output) const override;
};

}  // namespace blocksim
