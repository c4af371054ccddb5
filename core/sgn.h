#pragma once

namespace blocksim {

// sgn(x) with sgn(0) = 0, as the paper's equations use it.
constexpr double Sgn(double x) { return static_cast<double>((x > 0) - (x < 0)); }

}  // namespace blocksim
