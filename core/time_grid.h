#pragma once
// The times of a uniform grid, start + k * step, computed from the integer k rather than by
// adding the step again and again, so that time advances exactly whatever the run's length.
//
// When start and step are short decimals, as a diagram writes them (0, 1e-4, 0.001, 2.5), each
// grid time is the double nearest to the exact decimal start + k * step: start * 10^p and
// step * 10^p are exact integers, their sum start * 10^p + k * step * 10^p is exact below 2^53,
// and one division by the exact 10^p rounds it correctly. So step 9 of 1e-3 is 0.009, not the
// 0.009000000000000001 that 9 * 0.001 gives, and the log prints grid times as written. Other
// grids (and indices past the exact range) take fma(k, step, start): one rounding.

#include <cstdint>
#include <string>

namespace blocksim {

class TimeGrid {
 public:
  TimeGrid() = default;
  TimeGrid(double start, double step);

  double At(std::int64_t k) const;
  // The largest k with At(k) <= time (negative before start).
  std::int64_t IndexAtOrBefore(double time) const;
  double step() const { return step_; }

 private:
  double start_ = 0;
  double step_ = 1;
  // start and step times 10^p as exact integers, and 10^p; scale_ is 0 when they are no short
  // decimals.
  std::int64_t scaled_start_ = 0;
  std::int64_t scaled_step_ = 0;
  double scale_ = 0;
  std::int64_t exact_indices_ = 0;  // |k| below this keeps k * scaled_step_ an exact integer
};

// The shortest step that still moves time at the run's times: 1000 units in the last place of
// the larger of |start| and |stop| (of 1 for times below 1). Below it a step, a sample period or
// an output grid would stop time or carry an error of more than 0.1 % in every time; it is also
// where an adaptive solver's steps underflow (MinimumStep).
double TimeResolution(double start, double stop);
// For messages: "2.22e-13 s at t = 1.001 (1000 units in the last place)".
std::string DescribeTimeResolution(double start, double stop);

}  // namespace blocksim
