#include "blocks/indices/isu.h"

#include "blocks/parameter_rules.h"

namespace blocksim {
namespace {

constexpr ParameterRules kRules("Isu");

}  // namespace

Isu::Isu(const IndexWindow& window) : PerformanceIndex(kRules, window) { DeclareInput("u"); }

Isu::Isu(const Parameters& parameters)
    : Isu(WindowFrom(BlockRegistry::Complete(Describe(), parameters))) {}

double Isu::Integrand(const Context& context) const {
  const double u = context.input_value(kControl);
  return u * u;
}

BlockType Isu::Describe() {
  return {"Isu",
          "indices",
          "integral of the squared control signal, u^2",
          "J' = u^2 for t_start <= t < t_stop, else 0;  J(0) = 0",
          WindowSpecs(),
          [](const Parameters& p) { return std::make_unique<Isu>(p); }};
}

}  // namespace blocksim
