#include "blocks/sinks/itae.h"

#include <cmath>

#include "blocks/parameter_rules.h"

namespace blocksim {
namespace {

constexpr ParameterRules kRules("Itae");

}  // namespace

Itae::Itae(const IndexWindow& window) : PerformanceIndex(kRules, window) {
  DeclareInput("r");
  DeclareInput("y");
}

Itae::Itae(const Parameters& parameters)
    : Itae(WindowFrom(BlockRegistry::Complete(Describe(), parameters))) {}

double Itae::Integrand(const Context& context) const {
  return context.time() * std::abs(context.input_value(kReference) - context.input_value(kOutput));
}

BlockType Itae::Describe() {
  return {"Itae",
          "indices",
          "integral of time-weighted absolute error, t |r - y|",
          "J' = t |r - y| for t_start <= t < t_stop, else 0;  J(0) = 0",
          WindowSpecs(),
          [](const Parameters& p) { return std::make_unique<Itae>(p); }};
}

}  // namespace blocksim
