#include "core/run_limits.h"

#include <cmath>

#include "core/base/numbers.h"

namespace blocksim {
namespace {

// Grid counts from a span that is a whole number of steps up to rounding: 10 / 1e-4 is
// 100000.00000000001 in double arithmetic, which is 100000 steps, not 100001.
double WholeIntervals(double span, double interval) {
  const double ratio = span / interval;
  const double nearest = std::round(ratio);
  return std::abs(ratio - nearest) <= 1e-9 * nearest ? nearest : std::ceil(ratio);
}

}  // namespace

RunSize PlannedRunSize(const SimulatorConfig& config) {
  const double span = config.stop - config.start;
  RunSize size;
  if (!(span > 0)) return size;
  if (IsFixedStep(config.solver) && config.step > 0) size.steps = WholeIntervals(span, config.step);
  if (config.output_step > 0) {
    size.log_rows = WholeIntervals(span, config.output_step) + 1;
  } else if (size.steps > 0) {
    size.log_rows = size.steps + 1;
  }
  return size;
}

void CheckRunLimits(const SimulatorConfig& config, const RunLimits& limits, const Origin& origin) {
  const RunSize size = PlannedRunSize(config);
  const std::string span =
      "(stop " + FormatNumber(config.stop) + " - start " + FormatNumber(config.start) + ")";
  if (size.steps > limits.max_steps) {
    throw Error(origin, "the run would take " + FormatNumber(size.steps) + " fixed steps, " + span +
                            " / step " + FormatNumber(config.step) + ", above the limit of " +
                            FormatNumber(limits.max_steps) + " (raise it with --max-steps)");
  }
  if (size.log_rows > limits.max_log_rows) {
    const std::string grid =
        config.output_step > 0
            ? " / output-step " + FormatNumber(config.output_step) + " + 1"
            : " / step " + FormatNumber(config.step) + " + 1 (without output-step, a row per step)";
    throw Error(origin, "the run would log " + FormatNumber(size.log_rows) + " rows per signal, " +
                            span + grid + ", above the limit of " +
                            FormatNumber(limits.max_log_rows) + " (raise it with --max-log-rows)");
  }
}

}  // namespace blocksim
