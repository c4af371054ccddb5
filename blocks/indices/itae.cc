#include "blocks/indices/itae.h"

#include <cmath>

namespace blocksim {
namespace {

const ParameterTable<IndexWindow>& Table() {
  static const ParameterTable<IndexWindow> table("Itae", WindowFields<IndexWindow>());
  return table;
}

}  // namespace

Itae::Itae(const IndexWindow& window)
    : PerformanceIndex(Table().block_type(), Table().Check(window)),
      reference_(DeclareInput("r")),
      output_(DeclareInput("y")) {}

double Itae::Integrand(const Context& context) const {
  return context.time() * std::abs(context.input_value(reference_) - context.input_value(output_));
}

BlockType Itae::Describe() {
  return DescribeBlock<Itae>(Table(), BlockCategory::kIndices,
                             "integral of time-weighted absolute error, t |r - y|",
                             "J' = t |r - y| for t_start <= t < t_stop, else 0;  J(0) = 0");
}

}  // namespace blocksim
