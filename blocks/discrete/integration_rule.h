#pragma once
// The one-step rules a sampled block integrates with, as weights of the integrand now and one
// sample ago:
//
//   y[k] = y[k-1] + T (now * u[k] + previous * u[k-1])
//
//   forward      now = 0,    previous = 1     (forward Euler, y[k] uses u up to k - 1)
//   backward     now = 1,    previous = 0     (backward Euler)
//   trapezoidal  now = 1/2,  previous = 1/2   (the bilinear / Tustin rule)

#include <string>

#include "core/parameter_rule.h"

namespace blocksim {

struct IntegrationRule {
  double now = 0;
  double previous = 1;
};

// The rule a method parameter names; the parameter's value obeys IntegrationMethods().
IntegrationRule ToIntegrationRule(const std::string& method);

// The parameter rule of a method: one of "forward", "backward", "trapezoidal".
ParameterRule IntegrationMethods();

}  // namespace blocksim
