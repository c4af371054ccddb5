#include "blocks/adrc/fal.h"

#include <cmath>

#include "core/sgn.h"

namespace blocksim {

double SignedPower(double e, double alpha) {
  if (e == 0) return 0;
  return Sgn(e) * std::pow(std::abs(e), alpha);
}

double Fal(double e, double alpha, double delta) {
  if (delta > 0 && std::abs(e) <= delta) return e / std::pow(delta, 1 - alpha);
  return SignedPower(e, alpha);
}

}  // namespace blocksim
