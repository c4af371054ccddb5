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
    : TrackingErrorIndex(Table().block_type(), Table().Check(window)) {}

double Itae::Integrand(const Context& context) const {
  return context.time() * std::abs(Error(context));
}

BlockType Itae::Describe() {
  return DescribeBlock<Itae>(Table(), BlockCategory::kIndices,
                             "integral of time-weighted absolute error, t |r - y|",
                             "J' = t |r - y| for t_start <= t < t_stop, else 0;  J(0) = 0");
}

}  // namespace blocksim
