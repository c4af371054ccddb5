#include "blocks/indices/performance_index.h"

#include <cmath>

#include "core/base/numbers.h"
#include "core/parameter_rule.h"

namespace blocksim {

PerformanceIndex::PerformanceIndex(const std::string& type, const IndexWindow& window)
    : Block(type), window_(window), has_stop_(std::isfinite(window.t_stop)) {
  if (!(window.t_stop > window.t_start)) {
    FailParameter(type, "t_stop",
                  "must be later than t_start = " + FormatNumber(window.t_start) + ", got " +
                      FormatNumber(window.t_stop));
  }
  DeclareOutput("J", 1, "", Feedthrough::None(), OutputRole::kPerformanceIndex);
  DeclareContinuousState(Eigen::VectorXd::Zero(1), {"J"});
  DeclareZeroCrossings(has_stop_ ? 2 : 1);
}

void PerformanceIndex::CalcOutput(int, const Context& context, VectorRef output) const {
  output[0] = context.continuous_state()[0];
}

void PerformanceIndex::CalcDerivatives(const Context& context, VectorRef derivatives) const {
  const bool on = context.mode(0) >= 0 && (!has_stop_ || context.mode(1) < 0);
  derivatives[0] = on ? Integrand(context) : 0;
}

void PerformanceIndex::CalcZeroCrossings(const Context& context, VectorRef functions) const {
  functions[0] = context.time() - window_.t_start;
  if (has_stop_) functions[1] = context.time() - window_.t_stop;
}

double PerformanceIndex::NextTimeEvent(double time) const {
  if (time < window_.t_start) return window_.t_start;
  if (time < window_.t_stop) return window_.t_stop;
  return kNever;
}

TrackingErrorIndex::TrackingErrorIndex(const std::string& type, const IndexWindow& window)
    : PerformanceIndex(type, window), reference_(DeclareInput("r")), output_(DeclareInput("y")) {}

}  // namespace blocksim
