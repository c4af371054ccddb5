#pragma once
// The statistics summary.json gives of each performance index over a sweep's finished runs.
//
// Quantiles interpolate linearly between order statistics: with the n values sorted,
// x_0 <= ... <= x_(n-1), Q(p) = x_j + (h - j) (x_(j+1) - x_j) for h = (n - 1) p, j = floor(h).
// This is type 7 of Hyndman and Fan (1996), the default of numpy.quantile, R's quantile and
// Excel's PERCENTILE.INC, so the numbers can be checked with any of them.

#include <array>
#include <vector>

namespace blocksim {

inline constexpr std::array<double, 5> kSummaryQuantiles = {0.05, 0.25, 0.5, 0.75, 0.95};

struct Statistics {
  int count = 0;
  double mean = 0;
  double std = 0;  // sample standard deviation (n - 1); NaN for fewer than two values
  double min = 0;
  double max = 0;
  std::array<double, kSummaryQuantiles.size()> quantiles{};  // at kSummaryQuantiles
};

// Of at least one value, summed in the order given (so equal inputs give equal bits).
Statistics Describe(const std::vector<double>& values);

// Q(p) of `sorted` (ascending, not empty), for p in [0, 1].
double Quantile(const std::vector<double>& sorted, double p);

}  // namespace blocksim
