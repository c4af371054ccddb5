#pragma once
// Iae: integral of absolute error,
//
//   J = int_{t_start}^{t_stop} |r - y| dt
//
// |r - y| has a kink where y crosses r but no jump, so the integrand needs no zero crossing.
//
// Ports: inputs r (reference) and y (output); output J from the state only
// (performance_index.h).

#include "blocks/indices/performance_index.h"
#include "core/block_type.h"

namespace blocksim {

class Iae final : public TrackingErrorIndex {
 public:
  explicit Iae(const IndexWindow& window = {});
  static BlockType Describe();

  double Integrand(const Context& context) const override;
};

}  // namespace blocksim
