#include "apps/histogram.h"

#include <algorithm>
#include <cmath>

#include "apps/sweep_statistics.h"

namespace blocksim {

int BinCount(const std::vector<double>& values) {
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  const double n = static_cast<double>(sorted.size());
  if (sorted.empty() || sorted.front() == sorted.back()) return 1;
  const double iqr = Quantile(sorted, 0.75) - Quantile(sorted, 0.25);
  const double bins = iqr > 0
                          ? std::ceil((sorted.back() - sorted.front()) / (2 * iqr / std::cbrt(n)))
                          : std::ceil(std::sqrt(n));
  return static_cast<int>(std::clamp(bins, 1.0, static_cast<double>(kMaxBins)));
}

Histogram MakeHistogram(const std::vector<double>& values) {
  if (values.empty()) return {};
  const auto [low, high] = std::minmax_element(values.begin(), values.end());
  const int bins = BinCount(values);
  Histogram histogram{.counts = std::vector<int>(bins, 0)};
  for (int i = 0; i <= bins; ++i) {
    histogram.edges.push_back(i == bins ? *high : *low + (*high - *low) * i / bins);
  }
  for (const double value : values) {
    const double place = *high > *low ? (value - *low) / (*high - *low) * bins : 0;
    ++histogram.counts[std::min(static_cast<int>(place), bins - 1)];
  }
  return histogram;
}

}  // namespace blocksim
