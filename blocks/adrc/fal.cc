#include "blocks/adrc/fal.h"

#include <cmath>

namespace blocksim {

double Fal(double e, double alpha, double delta) {
  if (delta > 0 && std::abs(e) <= delta) return e / std::pow(delta, 1 - alpha);
  return SignedPower(e, alpha);
}

}  // namespace blocksim
