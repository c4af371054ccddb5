#pragma once
// The engine of Signal and FromFile: a source given at times t_0 < t_1 < ... < t_(n-1), one
// row of values per time.
//
//   method "linear": y = r_i + (t - t_i) / (t_(i+1) - t_i) (r_(i+1) - r_i),  t_i <= t <= t_(i+1)
//   method "hold":   y = r_i for t_i <= t < t_(i+1)
//   y = r_0 before t_0 and r_(n-1) from t_(n-1) on
//
// Every t_i is a time event, so major steps land on the kinks and jumps. The held row is kept
// in the workspace and changes only at a major step, so a solver stage at a step's end, on the
// coming jump, still sees the row of the step.

#include <string>
#include <vector>

#include "blocks/workspace_block.h"

namespace blocksim {

class TimeTableSource : public WorkspaceBlock {
 public:
  void CalcOutput(int port, const Context& context, VectorRef output) const override;
  double NextTimeEvent(double time) const override;
  bool AdvanceMajorStep(const Context& context) const override;

 protected:
  // Declares output y of width `width`, once the table is known.
  TimeTableSource(std::string type, bool hold);
  // `values` row by row, `width` per time; checked against `times` for `type`'s parameters
  // `times_name` and `values_name`.
  void SetTable(std::vector<double> times, std::vector<double> values, int width,
                const std::string& times_name, const std::string& values_name);

 private:
  bool hold_;
  int width_ = 1;
  std::vector<double> times_;
  std::vector<double> values_;
};

}  // namespace blocksim
