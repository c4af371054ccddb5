#pragma once
// A sweep's progress on a terminal, one line redrawn in place:
//   omega0_sweep [###########-------------------]  9/24 runs, 1 failed, 0:12 left
// The time left is the time so far scaled by the runs still to go. It redraws at most ten times
// a second (and at the last run), so that a study of many short runs does not flood the terminal.

#include <chrono>
#include <ostream>
#include <string>

#include "apps/terminal_line.h"

namespace blocksim {

class SweepProgress {
 public:
  SweepProgress(std::ostream& out, std::string label, int total);
  SweepProgress(const SweepProgress&) = delete;
  SweepProgress& operator=(const SweepProgress&) = delete;
  ~SweepProgress() { Clear(); }

  // `done` runs have finished, `failed` of them with an error.
  void Update(int done, int failed);
  // Erases the line, so that what follows starts on a clean one.
  void Clear() { line_.Clear(); }

 private:
  using Clock = std::chrono::steady_clock;

  TerminalLine line_;
  std::string label_;
  int total_;
  Clock::time_point start_ = Clock::now();
  Clock::time_point drawn_at_{};
};

// "0:42", "12:05", "1:02:03": whole seconds.
std::string FormatDuration(double seconds);

}  // namespace blocksim
