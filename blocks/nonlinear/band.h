#pragma once
// The band [lower, upper] that Saturation, DeadZone and Pid's limits switch on, as two zero
// crossings per element, g_(2i) = u_i - upper and g_(2i+1) = u_i - lower, and the side each
// element held at the start of the major step. The branch a block takes follows that side, so
// its output is continuous in u within a step and the engine moves each switch to its crossing.

#include <string>

#include "core/block.h"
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

// A block of n elements that maps each input element by its side of the band: input u (width n)
// -> output y (width n; feedthrough from u), and the band's crossings.
class BandBlock : public Block {
 public:
  void CalcZeroCrossings(const Context& context, VectorRef functions) const final;

 protected:
  // Requires lower < upper (FailParameter for `type`'s parameter lower otherwise).
  BandBlock(std::string type, double lower, double upper, int width);

  const double lower_;
  const double upper_;
  int u_;
};

}  // namespace blocksim
