#pragma once
// Ise: integral of squared error,
//
//   J = int_{t_start}^{t_stop} (r - y)^2 dt
//
// Ports: inputs r (reference) and y (output); output J from the state only
// (performance_index.h).

#include "blocks/indices/performance_index.h"
#include "core/block_registry.h"

namespace blocksim {

class Ise final : public PerformanceIndex {
 public:
  static constexpr int kReference = 0;  // input r
  static constexpr int kOutput = 1;     // input y

  explicit Ise(const IndexWindow& window = {});
  explicit Ise(const Parameters& parameters);
  static BlockType Describe();

  double Integrand(const Context& context) const override;
};

}  // namespace blocksim
