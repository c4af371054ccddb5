#pragma once
// Grid axes written as ranges, expanded into the values a grid runs. Both ends are the values
// written, exactly (a sweep's first and last runs are the ones asked for):
//
//   linspace(start, stop, n):  v_i = start + ((stop - start) i) / (n - 1)
//   logspace(start, stop, n):  v_i = 10^(l_0 + ((l_1 - l_0) i) / (n - 1)),  l_0, l_1 = log10 of
//                                                                           start, stop
//   for 0 < i < n - 1; v_0 = start and v_(n-1) = stop.
//
// logspace is geometric, v_(i+1) / v_i = (stop / start)^(1 / (n - 1)); it is interpolated in
// log10 so that decades come out as the numbers they are written as ("0.001 1000 7" gives
// 0.01 and 100, not 0.009999999999999998). It takes its ends themselves, not their exponents
// (NumPy's geomspace, not MATLAB's logspace): "1 100 5" is 1, 3.16, 10, 31.6, 100.

#include <optional>
#include <string>
#include <vector>

namespace blocksim {

// Why the axis cannot be made, or nothing: ends that are not finite or are equal, a count below
// 2 or above kMaxRuns, and for logspace an end that is not positive.
std::optional<std::string> CheckLinspace(double start, double stop, int count);
std::optional<std::string> CheckLogspace(double start, double stop, int count);

// Throw blocksim::Error with the Check message.
std::vector<double> Linspace(double start, double stop, int count);
std::vector<double> Logspace(double start, double stop, int count);

}  // namespace blocksim
