#pragma once
// DiscreteIntegrator: a sampled integrator with a choice of rule, limits and a reset, at the
// sample hits t_k = offset + k * period (T = period):
//
//   v[k] = y[k-1] + K T (now * u[k] + previous * u[k-1])     (blocks/discrete/integration_rule.h:
//                                                              forward, backward, trapezoidal)
//   y[k] = min(max(v[k], lower), upper)
//   y[k] = x0   instead, when the reset input fires at t_k   (blocks/discrete/reset_trigger.h)
//
// with y[-1] = x0 and u[-1] = 0, so that forward Euler starts at y[0] = x0. The limits clip the
// state itself, so an integrator held at a limit leaves it as soon as its input changes sign
// (no windup). y is held between hits and is x0 before the first one. The input is read as it
// stands just before a hit (see discrete_state_space.h).
//
// Ports: input u (width n, any unit) and, when reset is not "none", input reset (width 1) ->
// output y (width n, the unit of u times seconds; no feedthrough).

#include <limits>
#include <string>
#include <vector>

#include "blocks/discrete/integration_rule.h"
#include "blocks/discrete/reset_trigger.h"
#include "blocks/discrete/sample_time_settings.h"
#include "core/block.h"
#include "core/block_type.h"

namespace blocksim {

// Requires lower <= x0 <= upper.
struct DiscreteIntegratorSettings : SampleTimeSettings {
  std::string method = "forward";  // "forward", "backward" or "trapezoidal"
  double gain = 1;                 // K
  std::vector<double> x0 = {0};    // one value, or n
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  std::string reset = "none";  // "none", "rising" or "level"
  int width = 1;               // n
};

class DiscreteIntegrator final : public Block {
 public:
  explicit DiscreteIntegrator(const DiscreteIntegratorSettings& settings);
  static BlockType Describe();

  void CalcOutput(int port, const Context& context, VectorRef output) const override;
  void CalcDiscreteUpdate(const Context& context, VectorRef next_state) const override;

 private:
  IntegrationRule rule_;
  double step_gain_;  // K T
  Eigen::VectorXd x0_;
  double lower_;
  double upper_;
  ResetTrigger reset_;
  int width_;
  int u_;
  int reset_input_ = -1;
};

}  // namespace blocksim
