#include "apps/sweep_statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace blocksim {

double Quantile(const std::vector<double>& sorted, double p) {
  const double h = (sorted.size() - 1) * p;
  const size_t j = static_cast<size_t>(std::floor(h));
  if (j + 1 >= sorted.size()) return sorted.back();
  return sorted[j] + (h - j) * (sorted[j + 1] - sorted[j]);
}

Statistics Describe(const std::vector<double>& values) {
  Statistics s;
  s.count = static_cast<int>(values.size());
  double sum = 0;
  for (const double v : values) sum += v;
  s.mean = sum / s.count;
  double squares = 0;
  for (const double v : values) squares += (v - s.mean) * (v - s.mean);
  s.std =
      s.count > 1 ? std::sqrt(squares / (s.count - 1)) : std::numeric_limits<double>::quiet_NaN();
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  s.min = sorted.front();
  s.max = sorted.back();
  for (size_t i = 0; i < kSummaryQuantiles.size(); ++i) {
    s.quantiles[i] = Quantile(sorted, kSummaryQuantiles[i]);
  }
  return s;
}

}  // namespace blocksim
