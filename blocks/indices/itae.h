#pragma once
// Itae: integral of time-weighted absolute error, the paper's tracking index (Section 6):
//
//   J = int_{t_start}^{t_stop} t |r - y| dt
//
// The weight is the absolute time t (the paper integrates from 0). |r - y| has a kink where
// y crosses r but no jump, so the integrand needs no zero crossing.
//
// Ports: inputs r (reference) and y (output); output J from the state only
// (performance_index.h).

#include "blocks/indices/performance_index.h"
#include "core/block_type.h"

namespace blocksim {

class Itae final : public TrackingErrorIndex {
 public:
  explicit Itae(const IndexWindow& window = {});
  static BlockType Describe();

  double Integrand(const Context& context) const override;
};

}  // namespace blocksim
