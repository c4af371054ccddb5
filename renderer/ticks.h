#pragma once
// Tick positions and labels for a linear axis.
//
// The step is m * 10^e with m in {1, 2, 2.5, 5}: the smallest such step that gives at most
// `max_intervals` intervals over [lo, hi]. Ticks are the multiples k * step inside [lo, hi].
// Each value is computed as (k m) * 10^e or (k m) / 10^-e, the double nearest the decimal
// number, and its label is printed with exactly the decimals the step needs (one more for
// m = 2.5), so 3 * 0.1 reads "0.3" and never "0.30000000000000004". When the largest tick is
// below 1e-4 or at least 1e5 in magnitude the labels are divided by a power of ten that is shown
// once beside the axis ("×10⁻⁶"). Negative labels use the typographic minus sign U+2212.

#include <string>
#include <vector>

namespace blocksim::renderer {

struct TickSet {
  std::vector<double> values;       // increasing, inside [lo, hi] to a billionth of a step
  std::vector<std::string> labels;  // one per value
  std::string multiplier;           // e.g. "×10⁻⁶", or empty when labels are plain values
  double step = 0;
};

// Requires finite lo < hi and max_intervals >= 1. Any such limits get finite ticks: a span
// wider than the largest double may take one interval more than max_intervals, and limits
// closer than 1e-307 may have no tick between them.
TickSet ComputeTicks(double lo, double hi, int max_intervals);

// How many intervals fit along an axis of `length` pixels when labels need `spacing` pixels
// each, clamped to [1, 9] as matplotlib's default locator does.
int MaxTickIntervals(double length, double spacing);

}  // namespace blocksim::renderer
