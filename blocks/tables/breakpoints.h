#pragma once
// Breakpoints of a lookup table or a time table: where a point falls among them, for linear
// interpolation or for holding the value of the breakpoint at or below it. Shared by Lookup1D,
// Lookup2D, Signal and FromFile.

#include <string>
#include <vector>

namespace blocksim {

// "clip" holds the end values beyond the ends; "extrapolate" continues the end segments.
const std::vector<std::string>& BeyondChoices();

// x in the segment [x_i, x_(i+1)] (i from 0 to n - 2): value = y_i + fraction (y_(i+1) - y_i).
// Beyond the ends the end segment, with the fraction outside [0, 1] when extrapolating and
// clamped to it when clipping.
struct Bracket {
  int index = 0;
  double fraction = 0;
};
Bracket Locate(const std::vector<double>& breakpoints, double x, bool extrapolate);

inline double Interpolate(const Bracket& at, double y0, double y1) {
  return y0 + at.fraction * (y1 - y0);
}

// The index of the last breakpoint at or below x; 0 below the first.
int HeldIndex(const std::vector<double>& breakpoints, double x);

// At least two breakpoints, strictly increasing; FailParameter for `name` of `type` otherwise.
void CheckBreakpoints(const std::string& type, const std::string& name,
                      const std::vector<double>& breakpoints);

}  // namespace blocksim
