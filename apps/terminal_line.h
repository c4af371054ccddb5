#pragma once
// One line of a terminal redrawn in place, for progress displays: each drawing returns to the
// start of the line and blanks what a longer earlier drawing left.

#include <cstddef>
#include <ostream>
#include <string>

namespace blocksim {

inline constexpr int kBarWidth = 30;

// "[####------...]": `filled` cells of kBarWidth filled.
std::string Bar(int filled);

class TerminalLine {
 public:
  explicit TerminalLine(std::ostream& out) : out_(out) {}

  void Draw(const std::string& line);
  // Erases the line, so that what follows starts on a clean one; nothing if nothing was drawn.
  void Clear();

 private:
  std::ostream& out_;
  std::size_t drawn_width_ = 0;
};

}  // namespace blocksim
