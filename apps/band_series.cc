#include "apps/band_series.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>

namespace blocksim {

renderer::Series BandSeries(const std::vector<double>& x, const std::vector<double>& low,
                            const std::vector<double>& high, std::string color, std::string label) {
  renderer::Series band{.label = std::move(label), .color = std::move(color)};
  if (x.empty()) return band;
  const double spacing = (x.back() - x.front()) / kBandStrokes;
  bool upward = true;
  // Each stroke runs from where the previous ended, so the joining segments follow the edges.
  const auto stroke = [&](double at, double from_low, double to_high) {
    band.x.insert(band.x.end(), {at, at});
    if (upward) {
      band.y.insert(band.y.end(), {from_low, to_high});
    } else {
      band.y.insert(band.y.end(), {to_high, from_low});
    }
    upward = !upward;
  };
  stroke(x[0], low[0], high[0]);
  for (size_t i = 1; i < x.size(); ++i) {
    const double width = x[i] - x[i - 1];
    const int pieces = spacing > 0 ? std::max(1, static_cast<int>(std::ceil(width / spacing))) : 1;
    for (int k = 1; k <= pieces; ++k) {
      const double f = static_cast<double>(k) / pieces;
      stroke(x[i - 1] + f * width, low[i - 1] + f * (low[i] - low[i - 1]),
             high[i - 1] + f * (high[i] - high[i - 1]));
    }
  }
  return band;
}

}  // namespace blocksim
