#include "blocks/indices/ise.h"

namespace blocksim {
namespace {

const ParameterTable<IndexWindow>& Table() {
  static const ParameterTable<IndexWindow> table("Ise", WindowFields<IndexWindow>());
  return table;
}

}  // namespace

Ise::Ise(const IndexWindow& window)
    : TrackingErrorIndex(Table().block_type(), Table().Check(window)) {}

double Ise::Integrand(const Context& context) const {
  const double e = Error(context);
  return e * e;
}

BlockType Ise::Describe() {
  return DescribeBlock<Ise>(Table(), BlockCategory::kIndices,
                            "integral of squared error, (r - y)^2",
                            "J' = (r - y)^2 for t_start <= t < t_stop, else 0;  J(0) = 0");
}

}  // namespace blocksim
