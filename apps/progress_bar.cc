#include "apps/progress_bar.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/base/numbers.h"

namespace blocksim {
namespace {

constexpr int kBarWidth = 30;

}  // namespace

ProgressBar::ProgressBar(std::ostream& out, std::string label, double start, double stop)
    : out_(out), label_(std::move(label)), start_(start), stop_(stop) {}

void ProgressBar::Update(double time) {
  const double fraction =
      stop_ > start_ ? std::clamp((time - start_) / (stop_ - start_), 0.0, 1.0) : 1.0;
  const int percent = static_cast<int>(std::floor(fraction * 100));
  if (percent == shown_percent_) return;
  shown_percent_ = percent;
  const int filled = percent * kBarWidth / 100;
  char numbers[96];
  std::snprintf(numbers, sizeof numbers, "] %3d%%  t = %.3g s of %s s", percent, time,
                FormatNumber(stop_).c_str());
  const std::string line =
      label_ + " [" + std::string(filled, '#') + std::string(kBarWidth - filled, '-') + numbers;
  out_ << '\r' << line;
  if (line.size() < drawn_width_) out_ << std::string(drawn_width_ - line.size(), ' ');
  out_ << std::flush;
  drawn_width_ = std::max(drawn_width_, line.size());
}

void ProgressBar::Clear() {
  if (drawn_width_ == 0) return;
  out_ << '\r' << std::string(drawn_width_, ' ') << '\r' << std::flush;
  drawn_width_ = 0;
  shown_percent_ = -1;
}

}  // namespace blocksim
