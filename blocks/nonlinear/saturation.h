#pragma once
// Saturation: the limiter, clipping its input to [lower, upper] element by element (the drive's
// +-12 V voltage limit, for instance).
//
//   y = upper   if u > upper
//   y = lower   if u < lower
//   y = u       otherwise
//
// The branch is the element's side of the band, from the modes of its crossings u_i - upper and
// u_i - lower (band.h), so the engine moves each switch to the located crossing.
//
// Ports: input u (width n, any unit) -> output y (width n, any unit; feedthrough from u).

#include "blocks/nonlinear/band.h"
#include "core/block_type.h"

namespace blocksim {

// Requires lower < upper; either may be infinite for a one-sided limit.
struct SaturationSettings {
  double lower = -1;
  double upper = 1;
  int width = 1;  // n
};

class Saturation final : public BandBlock {
 public:
  explicit Saturation(const SaturationSettings& settings);
  static BlockType Describe();

  void CalcOutput(int port, const Context& context, VectorRef output) const override;
};

}  // namespace blocksim
