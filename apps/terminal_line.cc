#include "apps/terminal_line.h"

#include <algorithm>

namespace blocksim {

std::string Bar(int filled) {
  return "[" + std::string(filled, '#') + std::string(kBarWidth - filled, '-') + "]";
}

void TerminalLine::Draw(const std::string& line) {
  out_ << '\r' << line;
  if (line.size() < drawn_width_) out_ << std::string(drawn_width_ - line.size(), ' ');
  out_ << std::flush;
  drawn_width_ = std::max(drawn_width_, line.size());
}

void TerminalLine::Clear() {
  if (drawn_width_ == 0) return;
  out_ << '\r' << std::string(drawn_width_, ' ') << '\r' << std::flush;
  drawn_width_ = 0;
}

}  // namespace blocksim
