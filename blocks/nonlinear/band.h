#pragma once
// The band [lower, upper] that Saturation and DeadZone switch on, as two zero crossings per
// element, g_(2i) = u_i - upper and g_(2i+1) = u_i - lower, and the side each element held at
// the start of the major step.

#include "core/context.h"
#include "core/eigen_types.h"

namespace blocksim {

inline void CalcBandCrossings(ConstVectorRef u, double lower, double upper, VectorRef functions) {
  for (Eigen::Index i = 0; i < u.size(); ++i) {
    functions[2 * i] = u[i] - upper;
    functions[2 * i + 1] = u[i] - lower;
  }
}

// +1 above the band, -1 below it, 0 inside it or on an edge, for element `i`.
inline int BandSide(const Context& context, Eigen::Index i) {
  const int k = static_cast<int>(2 * i);
  return context.mode(k) > 0 ? 1 : context.mode(k + 1) < 0 ? -1 : 0;
}

}  // namespace blocksim
