#include "blocks/indices/iae.h"

#include <cmath>

namespace blocksim {
namespace {

const ParameterTable<IndexWindow>& Table() {
  static const ParameterTable<IndexWindow> table("Iae", WindowFields<IndexWindow>());
  return table;
}

}  // namespace

Iae::Iae(const IndexWindow& window)
    : PerformanceIndex(Table().block_type(), Table().Check(window)),
      reference_(DeclareInput("r")),
      output_(DeclareInput("y")) {}

double Iae::Integrand(const Context& context) const {
  return std::abs(context.input_value(reference_) - context.input_value(output_));
}

BlockType Iae::Describe() {
  return DescribeBlock<Iae>(Table(), BlockCategory::kIndices, "integral of absolute error, |r - y|",
                            "J' = |r - y| for t_start <= t < t_stop, else 0;  J(0) = 0");
}

}  // namespace blocksim
