#pragma once
// UnitDelay: delays its input by one sample period, element by element.
//
//   y[k] = u[k-1],   y[0] = x0   at the sample hits t_k = offset + k * period
//
// the DiscreteStateSpace with A = 0, B = C = I, D = 0 (its header says how the output is held
// and when the input is read); the output before the first hit is x0 too.
//
// Ports: input u (width n, any unit) -> output y (width n, any unit; no feedthrough).

#include <vector>

#include "blocks/discrete/discrete_state_space.h"

namespace blocksim {

struct UnitDelaySettings : SampleTimeSettings {
  std::vector<double> x0 = {0};  // the output until the second hit: one value, or n
  int width = 1;                 // n
};

class UnitDelay final : public DiscreteStateSpace {
 public:
  explicit UnitDelay(const UnitDelaySettings& settings);
  static BlockType Describe();
};

}  // namespace blocksim
