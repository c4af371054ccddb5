#pragma once
// The plant order n that the ADRC blocks accept. Real ADRC designs use n = 1 to 3; the bound
// keeps an observer's gains (binomial coefficients times w0^i) and its n + 1 states within
// reach of double precision, and a typo from building a million-state observer.

#include "core/parameter_rule.h"

namespace blocksim {

inline constexpr int kMaxAdrcOrder = 64;

inline ParameterRule AdrcOrder() { return InRange(1, kMaxAdrcOrder); }

}  // namespace blocksim
