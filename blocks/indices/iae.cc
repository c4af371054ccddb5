#include "blocks/indices/iae.h"

#include <cmath>

#include "blocks/parameter_rules.h"

namespace blocksim {
namespace {

constexpr ParameterRules kRules("Iae");

}  // namespace

Iae::Iae(const IndexWindow& window) : PerformanceIndex(kRules, window) {
  DeclareInput("r");
  DeclareInput("y");
}

Iae::Iae(const Parameters& parameters)
    : Iae(WindowFrom(BlockRegistry::Complete(Describe(), parameters))) {}

double Iae::Integrand(const Context& context) const {
  return std::abs(context.input_value(kReference) - context.input_value(kOutput));
}

BlockType Iae::Describe() {
  return {"Iae",
          "indices",
          "integral of absolute error, |r - y|",
          "J' = |r - y| for t_start <= t < t_stop, else 0;  J(0) = 0",
          WindowSpecs(),
          [](const Parameters& p) { return std::make_unique<Iae>(p); }};
}

}  // namespace blocksim
