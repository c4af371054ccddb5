#pragma once
// DiscreteFilter: an FIR or IIR digital filter applied to each element of a vector signal, at
// the sample hits t_k = offset + k * period.
//
//   a_0 y_j[k] = b_0 u_j[k] + ... + b_N u_j[k-N] - a_1 y_j[k-1] - ... - a_N y_j[k-N]
//
// for every element j, from rest. The denominator {1} (the default) makes it an FIR filter,
// y[k] = sum_i b_i u[k-i] (a moving average is b_i = 1 / (N + 1)); otherwise it is IIR. Each
// element is the DiscreteTransferFunction of the same coefficients (same realisation, same
// holding of the output and reading of the input).
//
// Ports: input u (width w, any unit) -> output y (width w, any unit; no feedthrough).

#include <vector>

#include "blocks/discrete/discrete_state_space.h"

namespace blocksim {

struct DiscreteFilterSettings : SampleTimeSettings {
  std::vector<double> numerator = {};     // b_0 .. b_N, coefficients of z^0, z^-1, ...
  std::vector<double> denominator = {1};  // a_0 .. a_N; {1}: FIR
  int width = 1;                          // w
};

class DiscreteFilter final : public DiscreteStateSpace {
 public:
  explicit DiscreteFilter(const DiscreteFilterSettings& settings);
  static BlockType Describe();
};

}  // namespace blocksim
