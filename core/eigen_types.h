#pragma once
// Vector views used at the block boundary: blocks read and write straight into the engine's
// contiguous buffers through these maps, so an evaluation never allocates.

#include <Eigen/Core>

namespace blocksim {

using VectorRef = Eigen::Map<Eigen::VectorXd>;
using ConstVectorRef = Eigen::Map<const Eigen::VectorXd>;

}  // namespace blocksim
