#pragma once
// DiscretePid: the PID controller of pid_settings.h as a controller sampled every T seconds runs
// it, at the hits t_k = offset + k * period, its integral and derivative filter stepped by one
// rule (integration_rule.h: forward, backward or trapezoidal; weights now, previous):
//
//   e = r - y,  e_d = c r - y   at t_k
//   x_i[k] = x_i[k-1] + T Ki (now e[k] + previous e[k-1])      (not while clamping holds it)
//                     + T Kb (u[k-1] - v[k-1])  [back-calculation]
//                     + T Kt (track[k] - u[k-1])  [tracking on]
//   x_f[k] (1 + T N now) = x_f[k-1] + T N (now e_d[k] + previous (e_d[k-1] - x_f[k-1]))
//   v[k] = Kp (b r - y) + x_i[k] + Kd N (e_d[k] - x_f[k]),   u[k] = clip(v[k], lower, upper)
//
// from zero state (e[-1] = e_d[-1] = 0). The anti-windup terms use the previous sample's excess
// v - u, as a controller can only know it after computing u; clamping holds the integral while
// u[k-1] was limited and the integral's step would push further into the limit. When the reset
// input fires
// (reset_trigger.h) the integral restarts from 0 and the filter from e_d[k], so that the reset
// sample has neither integral nor derivative kick. u[k] is held until the next hit and is 0
// before the first; the inputs are read as they stand just before a hit (discrete_state_space.h).
//
// Ports: inputs r, y, with tracking on track, with reset not "none" reset -> output u
// (no feedthrough).

#include <string>

#include "blocks/discrete/integration_rule.h"
#include "blocks/discrete/reset_trigger.h"
#include "blocks/discrete/sample_time_settings.h"
#include "blocks/math/pid_settings.h"
#include "core/block.h"
#include "core/block_type.h"

namespace blocksim {

struct DiscretePidSettings : PidSettings, SampleTimeSettings {
  std::string method = "forward";  // "forward", "backward" or "trapezoidal"
};

class DiscretePid final : public Block {
 public:
  explicit DiscretePid(const DiscretePidSettings& settings);
  static BlockType Describe();

  void CalcOutput(int port, const Context& context, VectorRef output) const override;
  void CalcDiscreteUpdate(const Context& context, VectorRef next_state) const override;

 private:
  PidLaw law_;
  IntegrationRule rule_;
  double period_;
  ResetTrigger reset_;
  int r_;
  int y_;
  int track_ = -1;
  int reset_input_ = -1;
};

}  // namespace blocksim
