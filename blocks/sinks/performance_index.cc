#include "blocks/sinks/performance_index.h"

#include <cmath>

#include "blocks/parameter_rules.h"
#include "core/numbers.h"

namespace blocksim {

PerformanceIndex::PerformanceIndex(const ParameterRules& rules, const IndexWindow& window)
    : Block(rules.block_type()), window_(window), has_stop_(std::isfinite(window.t_stop)) {
  rules.Finite("t_start", window.t_start);
  if (!(window.t_stop > window.t_start)) {
    rules.Fail("t_stop", "must be later than t_start = " + FormatNumber(window.t_start) + ", got " +
                             FormatNumber(window.t_stop));
  }
  DeclareOutput("J", 1, "", Feedthrough::None());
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

std::vector<ParameterSpec> PerformanceIndex::WindowSpecs() {
  const IndexWindow d;
  return {Number("t_start", d.t_start, "s", "integrate from this time on"),
          Number("t_stop", d.t_stop, "s", "integrate until this time; inf: to the end")};
}

IndexWindow PerformanceIndex::WindowFrom(const Parameters& p) {
  return {p.GetNumber("t_start"), p.GetNumber("t_stop")};
}

}  // namespace blocksim
