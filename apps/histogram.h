#pragma once
// Binning for the histograms of a study's results. The bin count is Freedman and Diaconis's:
// bins of width h = 2 IQR / n^(1/3) over [min, max], which adapts to the spread of the bulk and
// not to outliers (quartiles as summary.json's, sweep_statistics.h); when the interquartile range
// is zero (most values equal) it is ceil(sqrt(n)). Either way at most kMaxBins, so that a far
// outlier does not shred the plot into empty bins.

#include <vector>

namespace blocksim {

inline constexpr int kMaxBins = 100;

// At least 1; values are finite.
int BinCount(const std::vector<double>& values);

struct Histogram {
  std::vector<double> edges{};  // counts.size() + 1 increasing edges; equal ends for equal values
  std::vector<int> counts{};    // bin i is [edges[i], edges[i + 1]), the last one closed
};

// BinCount(values) bins of equal width from the smallest to the largest value; every value is
// counted once. Empty values give an empty histogram, equal ones a single bin.
Histogram MakeHistogram(const std::vector<double>& values);

}  // namespace blocksim
