#include "blocks/indices/ise.h"

#include "blocks/parameter_rules.h"

namespace blocksim {
namespace {

constexpr ParameterRules kRules("Ise");

}  // namespace

Ise::Ise(const IndexWindow& window) : PerformanceIndex(kRules, window) {
  DeclareInput("r");
  DeclareInput("y");
}

Ise::Ise(const Parameters& parameters)
    : Ise(WindowFrom(BlockRegistry::Complete(Describe(), parameters))) {}

double Ise::Integrand(const Context& context) const {
  const double e = context.input_value(kReference) - context.input_value(kOutput);
  return e * e;
}

BlockType Ise::Describe() {
  return {"Ise",
          "indices",
          "integral of squared error, (r - y)^2",
          "J' = (r - y)^2 for t_start <= t < t_stop, else 0;  J(0) = 0",
          WindowSpecs(),
          [](const Parameters& p) { return std::make_unique<Ise>(p); }};
}

}  // namespace blocksim
