#pragma once
// Colours: 8-bit RGBA values, the names a figure may use for them, and the default palette (the
// ten matplotlib "tab10" colours, in matplotlib's order).

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace blocksim::renderer {

struct Color {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;
  std::uint8_t a = 255;

  friend bool operator==(const Color&, const Color&) = default;
};

// The tab10 palette: series without a colour take entry i % 10 for the i-th series of an axes.
const std::array<Color, 10>& Tab10();

// Accepts "#rrggbb", "#rrggbbaa", "tab:blue" ... "tab:cyan" (the tab10 names, "tab:grey" too)
// and the plain names black, white, gray/grey, red, green, blue. Nothing for anything else.
std::optional<Color> ParseColor(std::string_view text);

}  // namespace blocksim::renderer
