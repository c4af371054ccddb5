#pragma once
// The power functions of nonlinear ADRC: Han's fal, eq. (6) of the paper,
//
//   fal(e, alpha, delta) = e / delta^(1 - alpha)     for |e| <= delta
//                          |e|^alpha sgn(e)          for |e| >  delta,
//
// and the signed power |e|^alpha sgn(e) it is built from. Both are continuous for alpha > 0
// (the two branches of fal meet at |e| = delta with value delta^alpha), so a block using them
// needs no zero crossing: the only non-smooth point, e = 0, is a kink or an infinite slope, not
// a jump.

#include <cmath>

#include "core/sgn.h"

namespace blocksim {

// |e|^alpha sgn(e), with the value 0 at e = 0 for every alpha (sgn(0) = 0, as in the paper,
// where pow alone would give 0^0 = 1 or 0 * inf). Inline: the observers and the feedback laws
// call it a few times in every evaluation.
inline double SignedPower(double e, double alpha) {
  if (e == 0) return 0;
  return Sgn(e) * std::pow(std::abs(e), alpha);
}

// Han's fal. delta = 0 (or less) leaves no linear part: fal = SignedPower(e, alpha), so the
// division 0 / 0^(1 - alpha) never happens.
double Fal(double e, double alpha, double delta);

}  // namespace blocksim
