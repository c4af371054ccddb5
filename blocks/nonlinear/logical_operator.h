#pragma once
// LogicalOperator: Boolean logic over its inputs, element by element, a non-zero input being
// true.
//
//   AND: y = 1 if every u_k != 0      NAND: not AND
//   OR:  y = 1 if some u_k != 0       NOR:  not OR
//   XOR: y = 1 if an odd number of u_k != 0
//   NOT: y = 1 if u_1 == 0 (one input)
//
// Logic signals come from blocks that switch at located crossings or sample hits (Compare,
// Relay, Switch, held sources), so they are constant inside a major step; the block declares no
// zero crossings of its own.
//
// Ports: inputs u1 .. um (width n each; m = inputs, 1 for NOT) -> output y (width n;
// feedthrough from all).

#include <string>
#include <vector>

#include "core/block.h"
#include "core/block_type.h"

namespace blocksim {

struct LogicalOperatorSettings {
  std::string op = "AND";  // AND, OR, XOR, NAND, NOR, NOT
  int inputs = 2;          // m
  int width = 1;           // n
};

class LogicalOperator final : public Block {
 public:
  explicit LogicalOperator(const LogicalOperatorSettings& settings);
  static BlockType Describe();

  void CalcOutput(int port, const Context& context, VectorRef output) const override;

 private:
  LogicalOperatorSettings settings_;
  std::vector<int> u_;
};

}  // namespace blocksim
