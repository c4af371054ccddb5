#include "blocks/discrete/integration_rule.h"

namespace blocksim {

IntegrationRule ToIntegrationRule(const std::string& method) {
  if (method == "backward") return {1, 0};
  if (method == "trapezoidal") return {0.5, 0.5};
  return {0, 1};
}

ParameterRule IntegrationMethods() { return OneOf({"forward", "backward", "trapezoidal"}); }

}  // namespace blocksim
