#include "apps/progress_bar.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/base/numbers.h"

namespace blocksim {

ProgressBar::ProgressBar(std::ostream& out, std::string label, double start, double stop)
    : line_(out), label_(std::move(label)), start_(start), stop_(stop) {}

void ProgressBar::Update(double time) {
  const double fraction =
      stop_ > start_ ? std::clamp((time - start_) / (stop_ - start_), 0.0, 1.0) : 1.0;
  const int percent = static_cast<int>(std::floor(fraction * 100));
  if (percent == shown_percent_) return;
  shown_percent_ = percent;
  const int filled = percent * kBarWidth / 100;
  char numbers[96];
  std::snprintf(numbers, sizeof numbers, " %3d%%  t = %.3g s of %s s", percent, time,
                FormatNumber(stop_).c_str());
  line_.Draw(label_ + " " + Bar(filled) + numbers);
}

void ProgressBar::Clear() {
  line_.Clear();
  shown_percent_ = -1;
}

}  // namespace blocksim
