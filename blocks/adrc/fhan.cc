#include "blocks/adrc/fhan.h"

#include <cmath>

#include "core/sgn.h"

namespace blocksim {

double Fhan(double x1, double x2, double r, double h) {
  const double d = r * h * h;
  const double a0 = h * x2;
  const double y = x1 + a0;
  double a = a0 + y;
  if (std::abs(y) > d) {
    const double a1 = std::sqrt(d * (d + 8 * std::abs(y)));
    a = a0 + Sgn(y) * (a1 - d) / 2;
  }
  if (std::abs(a) <= d) return -r * a / d;
  return -r * Sgn(a);
}

}  // namespace blocksim
