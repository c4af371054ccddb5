#include "apps/sweep_progress.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace blocksim {
namespace {

constexpr std::chrono::milliseconds kRedrawInterval(100);

}  // namespace

std::string FormatDuration(double seconds) {
  const long total = std::lround(std::max(seconds, 0.0));
  char text[32];
  if (total >= 3600) {
    std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", total / 3600, total / 60 % 60, total % 60);
  } else {
    std::snprintf(text, sizeof text, "%ld:%02ld", total / 60, total % 60);
  }
  return text;
}

SweepProgress::SweepProgress(std::ostream& out, std::string label, int total)
    : line_(out), label_(std::move(label)), total_(total) {}

void SweepProgress::Update(int done, int failed) {
  const Clock::time_point now = Clock::now();
  if (done < total_ && now - drawn_at_ < kRedrawInterval) return;
  drawn_at_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const std::string left =
      done > 0 ? FormatDuration(elapsed * (total_ - done) / done) + " left" : "--:-- left";
  const int filled = total_ > 0 ? done * kBarWidth / total_ : kBarWidth;
  line_.Draw(label_ + " " + Bar(filled) + "  " + std::to_string(done) + "/" +
             std::to_string(total_) + " runs, " + std::to_string(failed) + " failed, " + left);
}

}  // namespace blocksim
