#pragma once
// Lookup2D: a function of two inputs given as a table, interpolated bilinearly.
//
//   with r_i <= u1 <= r_(i+1), c_j <= u2 <= c_(j+1), a and b the fractions along them:
//   y = (1-a)(1-b) T_(i,j) + a (1-b) T_(i+1,j) + (1-a) b T_(i,j+1) + a b T_(i+1,j+1)
//   beyond the ends: "clip" holds the edge values, "extrapolate" continues the edge cells
//
// The table is `rows` (r, the breakpoints of u1), `columns` (c, those of u2) and `table`
// (T row by row: len(rows) * len(columns) values), or a CSV file whose first row holds the
// column breakpoints after one ignored cell and whose every other row holds a row breakpoint
// then that row of T. y is continuous and declares no zero crossings.
//
// Ports: inputs u1, u2 (width 1 each) -> output y (width 1; feedthrough from both).

#include <string>
#include <vector>

#include "core/block.h"
#include "core/block_type.h"

namespace blocksim {

struct Lookup2DSettings {
  std::vector<double> rows = {0, 1};
  std::vector<double> columns = {0, 1};
  std::vector<double> table = {0, 0, 0, 1};  // row by row
  std::string file{};                        // instead of rows, columns and table
  std::string beyond = "clip";
};

class Lookup2D final : public Block {
 public:
  explicit Lookup2D(const Lookup2DSettings& settings);
  static BlockType Describe();

  void CalcOutput(int port, const Context& context, VectorRef output) const override;

 private:
  double At(int row, int column) const { return table_[row * columns_.size() + column]; }

  std::vector<double> rows_;
  std::vector<double> columns_;
  std::vector<double> table_;
  bool extrapolate_;
  int u1_, u2_;
};

}  // namespace blocksim
