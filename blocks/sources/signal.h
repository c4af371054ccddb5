#pragma once
// Signal: a source given by an inline table of times and values, piecewise linear or held.
//
//   linear: y = v_i + (t - t_i) / (t_(i+1) - t_i) (v_(i+1) - v_i),  t_i <= t <= t_(i+1)
//   hold:   y = v_i for t_i <= t < t_(i+1)
//   y = v_0 before t_0 and v_(n-1) from t_(n-1) on
//
// Every t_i is a time event (blocks/sources/time_table_source.h), so steps land on the corners.
//
// Ports: output y (width 1).

#include <string>
#include <vector>

#include "blocks/sources/time_table_source.h"
#include "core/block_type.h"

namespace blocksim {

struct SignalSettings {
  std::vector<double> times = {0, 1};  // [s] strictly increasing
  std::vector<double> values = {0, 1};
  std::string method = "linear";
};

class Signal final : public TimeTableSource {
 public:
  explicit Signal(const SignalSettings& settings);
  static BlockType Describe();
};

}  // namespace blocksim
