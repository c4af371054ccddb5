#pragma once
// A one-line progress bar for a terminal, redrawn in place:
//   fig4_disturbance [###########-------------------]  38%  t = 3.8 s of 10 s
// It redraws only when the whole percentage changes, so it costs nothing per step.

#include <ostream>
#include <string>

#include "apps/terminal_line.h"

namespace blocksim {

class ProgressBar {
 public:
  ProgressBar(std::ostream& out, std::string label, double start, double stop);
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;
  ~ProgressBar() { Clear(); }

  void Update(double time);
  // Erases the bar, so that what follows starts on a clean line.
  void Clear();

 private:
  TerminalLine line_;
  std::string label_;
  double start_;
  double stop_;
  int shown_percent_ = -1;
};

}  // namespace blocksim
