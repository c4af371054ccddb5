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
    : TrackingErrorIndex(Table().block_type(), Table().Check(window)) {}

double Iae::Integrand(const Context& context) const { return std::abs(Error(context)); }

BlockType Iae::Describe() {
  return DescribeBlock<Iae>(Table(), BlockCategory::kIndices, "integral of absolute error, |r - y|",
                            "J' = |r - y| for t_start <= t < t_stop, else 0;  J(0) = 0");
}

}  // namespace blocksim
