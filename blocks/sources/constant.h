#pragma once
// Constant: a source holding a fixed value, scalar or vector.
//
//   y = value
//
// Ports: output y (width = number of elements of value, any unit).

#include <vector>

#include "core/block.h"
#include "core/block_type.h"

namespace blocksim {

struct ConstantSettings {
  std::vector<double> value = {1};  // at least one element; their number sets the width
};

class Constant final : public Block {
 public:
  explicit Constant(const ConstantSettings& settings);
  static BlockType Describe();

  void CalcOutput(int port, const Context& context, VectorRef output) const override;

 private:
  Eigen::VectorXd value_;
};

}  // namespace blocksim
