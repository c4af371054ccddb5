#pragma once
// Ise: integral of squared error,
//
//   J = int_{t_start}^{t_stop} (r - y)^2 dt
//
// Ports: inputs r (reference) and y (output); output J from the state only
// (performance_index.h).

#include "blocks/indices/performance_index.h"
#include "core/block_type.h"

namespace blocksim {

class Ise final : public TrackingErrorIndex {
 public:
  explicit Ise(const IndexWindow& window = {});
  static BlockType Describe();

  double Integrand(const Context& context) const override;
};

}  // namespace blocksim
