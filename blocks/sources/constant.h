#pragma once
// Constant: a source holding a fixed value, scalar or vector.
//
//   y = value
//
// Ports: output y (width = number of elements of value, any unit).

#include "core/block.h"
#include "core/block_registry.h"

namespace blocksim {

class Constant final : public Block {
 public:
  explicit Constant(Eigen::VectorXd value);
  explicit Constant(double value) : Constant(Eigen::VectorXd::Constant(1, value)) {}
  // From parameters completed with their defaults (BlockRegistry::Make does that).
  explicit Constant(const Parameters& parameters);
  static BlockType Describe();

  void CalcOutput(int port, const Context& context, VectorRef output) const override;

 private:
  Eigen::VectorXd value_;
};

}  // namespace blocksim
