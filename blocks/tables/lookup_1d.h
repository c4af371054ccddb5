#pragma once
// Lookup1D: a function of one input given as a table.
//
//   method "linear": y = y_i + (u - x_i) / (x_(i+1) - x_i) (y_(i+1) - y_i),  x_i <= u <= x_(i+1)
//   method "hold":   y = y_i for x_i <= u < x_(i+1) (y_0 below x_0, y_(n-1) from x_(n-1) on)
//   beyond the ends (linear): "clip" holds y_0 and y_(n-1); "extrapolate" continues the end
//   segments
//
// The table is `breakpoints` (x, strictly increasing) and `table` (y), or the first two columns
// of the CSV file `file` (blocks/tables/csv_table.h). The held table jumps at every breakpoint
// after the first: those are zero crossings g_k = u - x_k (k = 1 .. n-1), and the segment is
// read from their modes (held since the start of the major step), so no solver step straddles a
// jump. The linear table is continuous and declares none.
//
// Ports: input u (width 1) -> output y (width 1; feedthrough from u).

#include <string>
#include <vector>

#include "core/block.h"
#include "core/block_type.h"

namespace blocksim {

struct Lookup1DSettings {
  std::vector<double> breakpoints = {0, 1};
  std::vector<double> table = {0, 1};
  std::string file{};  // instead of breakpoints and table
  std::string method = "linear";
  std::string beyond = "clip";
};

class Lookup1D final : public Block {
 public:
  explicit Lookup1D(const Lookup1DSettings& settings);
  static BlockType Describe();

  void CalcOutput(int port, const Context& context, VectorRef output) const override;
  void CalcZeroCrossings(const Context& context, VectorRef functions) const override;

 private:
  std::vector<double> x_;
  std::vector<double> y_;
  bool hold_;
  bool extrapolate_;
  int u_;
};

}  // namespace blocksim
