#include "blocks/sources/time_table_source.h"

#include <algorithm>

#include "blocks/parameter_checks.h"
#include "blocks/tables/breakpoints.h"

namespace blocksim {
namespace {

// The row held since the last major step; -1 before the first.
struct HeldRow final : Workspace {
  void Reset() override { row = -1; }
  int row = -1;
};

}  // namespace

TimeTableSource::TimeTableSource(std::string type, bool hold)
    : WorkspaceBlock(std::move(type), std::type_identity<HeldRow>{}), hold_(hold) {}

void TimeTableSource::SetTable(std::vector<double> times, std::vector<double> values, int width,
                               const std::string& times_name, const std::string& values_name) {
  CheckBreakpoints(type(), times_name, times);
  CheckSize(type(), values_name, values.size(), times.size() * width,
            std::to_string(width) + " per time");
  times_ = std::move(times);
  values_ = std::move(values);
  width_ = width;
  DeclareOutput("y", width_, "", Feedthrough::None());
}

double TimeTableSource::NextTimeEvent(double time) const {
  const auto next = std::upper_bound(times_.begin(), times_.end(), time);
  return next == times_.end() ? kNever : *next;
}

bool TimeTableSource::AdvanceMajorStep(const Context& context) const {
  int& held = context.workspace<HeldRow>().row;
  const int row = HeldIndex(times_, context.time());
  const bool changed = hold_ && row != held;
  held = row;
  return changed;
}

void TimeTableSource::CalcOutput(int, const Context& context, VectorRef output) const {
  const double t = context.time();
  if (hold_) {
    const int held = context.workspace<HeldRow>().row;
    const int row = held < 0 ? HeldIndex(times_, t) : held;
    output = Eigen::Map<const Eigen::VectorXd>(values_.data() + row * width_, width_);
    return;
  }
  const Bracket at = Locate(times_, t, false);
  for (int k = 0; k < width_; ++k) {
    output[k] =
        Interpolate(at, values_[at.index * width_ + k], values_[(at.index + 1) * width_ + k]);
  }
}

}  // namespace blocksim
