#pragma once
// Isu: integral of the squared control signal, the paper's energy index (Section 6):
//
//   J = int_{t_start}^{t_stop} u^2 dt
//
// The paper does not say whether its u is the control before or after the +-12 V limiter; a
// diagram can wire one Isu to each.
//
// Ports: input u; output J from the state only (performance_index.h).

#include "blocks/indices/performance_index.h"
#include "core/block_type.h"

namespace blocksim {

class Isu final : public PerformanceIndex {
 public:
  explicit Isu(const IndexWindow& window = {});
  static BlockType Describe();

  double Integrand(const Context& context) const override;

 private:
  int control_;
};

}  // namespace blocksim
