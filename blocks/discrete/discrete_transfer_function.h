#pragma once
// DiscreteTransferFunction: a single-input single-output discrete-time system given by its
// transfer function in powers of z^-1, stepped at the sample hits t_k = offset + k * period.
//
//   H(z) = (b_0 + b_1 z^-1 + ... + b_N z^-N) / (a_0 + a_1 z^-1 + ... + a_N z^-N)
//
// that is, the difference equation
//
//   a_0 y[k] = b_0 u[k] + b_1 u[k-1] + ... + b_N u[k-N] - a_1 y[k-1] - ... - a_N y[k-N]
//
// from rest (u and y zero before the first hit). The shorter list is padded with zeros to N + 1
// coefficients and both are divided by a_0 (which must be nonzero: H is then causal). The
// realisation is the transposed direct form II, states s_1 .. s_N:
//
//   y[k] = b_0 u[k] + s_1[k],   s_i[k+1] = s_(i+1)[k] + b_i u[k] - a_i y[k]   (s_(N+1) = 0)
//
// stepped as a DiscreteStateSpace (its header says how the output is held and when the input is
// read).
//
// Ports: input u (width 1, any unit) -> output y (width 1, any unit; no feedthrough).

#include <vector>

#include "blocks/discrete/discrete_state_space.h"

namespace blocksim {

// Coefficients of z^0, z^-1, z^-2, ...: {1}, {1, -0.5} is 1 / (1 - 0.5 z^-1).
struct DiscreteTransferFunctionSettings : SampleTimeSettings {
  std::vector<double> numerator = {1};
  std::vector<double> denominator = {1, -0.5};  // the first is nonzero
};

class DiscreteTransferFunction final : public DiscreteStateSpace {
 public:
  explicit DiscreteTransferFunction(const DiscreteTransferFunctionSettings& settings);
  static BlockType Describe();

  // The transposed direct form II realisation of numerator / denominator described above;
  // errors name the parameters as block type `type` has them.
  static StateSpaceMatrices DirectFormRealisation(const std::string& type,
                                                  const std::vector<double>& numerator,
                                                  const std::vector<double>& denominator);
};

}  // namespace blocksim
