#include "blocks/indices/isu.h"

namespace blocksim {
namespace {

const ParameterTable<IndexWindow>& Table() {
  static const ParameterTable<IndexWindow> table("Isu", WindowFields<IndexWindow>());
  return table;
}

}  // namespace

Isu::Isu(const IndexWindow& window)
    : PerformanceIndex(Table().block_type(), Table().Check(window)), control_(DeclareInput("u")) {}

double Isu::Integrand(const Context& context) const {
  const double u = context.input_value(control_);
  return u * u;
}

BlockType Isu::Describe() {
  return DescribeBlock<Isu>(Table(), BlockCategory::kIndices,
                            "integral of the squared control signal, u^2",
                            "J' = u^2 for t_start <= t < t_stop, else 0;  J(0) = 0");
}

}  // namespace blocksim
