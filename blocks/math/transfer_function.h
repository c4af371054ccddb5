#pragma once
// TransferFunction: a single-input single-output linear system given by its transfer function,
// realised in controllable canonical form with zero initial state.
//
//   G(s) = (b_0 s^n + b_1 s^(n-1) + ... + b_n) / (s^n + a_1 s^(n-1) + ... + a_n)
//
// after dividing numerator and denominator by the denominator's leading coefficient (leading
// zeros of the numerator are dropped; G must be proper). The realisation is
//
//   dx_i/dt = x_(i+1)  (i < n),   dx_n/dt = -a_n x_1 - a_(n-1) x_2 - ... - a_1 x_n + u,
//   y = sum_i (b_(n+1-i) - a_(n+1-i) b_0) x_i + b_0 u,
//
// so y has feedthrough from u exactly when the numerator has the denominator's degree (b_0 != 0).
//
// Ports: input u (width 1, any unit) -> output y (width 1, any unit).

#include <vector>

#include "blocks/math/state_space.h"

namespace blocksim {

// Coefficients from the highest power of s down: {1}, {1, 1} is 1 / (s + 1).
struct TransferFunctionSettings {
  std::vector<double> numerator = {1};
  std::vector<double> denominator = {1, 1};  // the first is nonzero
};

class TransferFunction final : public StateSpace {
 public:
  explicit TransferFunction(const TransferFunctionSettings& settings);
  static BlockType Describe();

  // The controllable canonical realisation of numerator / denominator described above.
  static StateSpaceMatrices ControllableCanonicalForm(const std::vector<double>& numerator,
                                                      const std::vector<double>& denominator);
};

}  // namespace blocksim
