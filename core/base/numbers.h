#pragma once
// Locale-independent conversions between doubles and text: the shortest text that reads back to
// the same double, and a strict parse that accepts a number only if it is the whole text.

#include <optional>
#include <string>
#include <string_view>

namespace blocksim {

std::string FormatNumber(double value);

// Returns nothing unless `text` (surrounding blanks allowed) is exactly one number.
std::optional<double> ParseNumber(std::string_view text);

}  // namespace blocksim
