#pragma once
// FromFile: a source read from a CSV time series, piecewise linear or held.
//
//   each row of `file`: t_i, r_i1, ..., r_im    (t strictly increasing)
//   linear: y = r_i + (t - t_i) / (t_(i+1) - t_i) (r_(i+1) - r_i);  hold: y = r_i
//   y = r_0 before t_0 and r_(n-1) from t_(n-1) on
//
// The file is read when the block is built (blocks/tables/csv_table.h: a header line is
// allowed; a bad value or row, or a time not above the one before, is reported with the file's
// line and column). A diagram names the file relative to its own folder. Every t_i is a time
// event (blocks/sources/time_table_source.h).
//
// Ports: output y (width m, the file's columns after the time).

#include <string>

#include "blocks/sources/time_table_source.h"
#include "core/block_type.h"

namespace blocksim {

struct FromFileSettings {
  std::string file{};  // required
  std::string method = "linear";
};

class FromFile final : public TimeTableSource {
 public:
  explicit FromFile(const FromFileSettings& settings);
  static BlockType Describe();
};

}  // namespace blocksim
