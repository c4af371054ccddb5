#pragma once
// Compare: 1 where its input stands in a relation to a constant, 0 elsewhere.
//
//   y_i = 1 if u_i <op> constant, else 0,   <op> one of ==, !=, <, <=, >, >=
//
// Each relation has a word too, eq, ne, lt, le, gt, ge, so that a diagram need not write < as
// &lt; in XML: relation="lt" is relation="&lt;".
//
// Each element is a zero crossing g_i = u_i - constant and the relation is read from its mode
// (held since the start of the major step), so the output jumps only at a located crossing.
//
// Ports: input u (width n) -> output y (width n; feedthrough from u).

#include <string>

#include "core/block.h"
#include "core/block_type.h"

namespace blocksim {

struct CompareSettings {
  std::string relation = ">=";  // ==, !=, <, <=, >, >= or eq, ne, lt, le, gt, ge
  double constant = 0;
  int width = 1;  // n
};

class Compare final : public Block {
 public:
  explicit Compare(const CompareSettings& settings);
  static BlockType Describe();

  void CalcOutput(int port, const Context& context, VectorRef output) const override;
  void CalcZeroCrossings(const Context& context, VectorRef functions) const override;

 private:
  CompareSettings settings_;
  int u_;
};

}  // namespace blocksim
