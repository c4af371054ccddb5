#include "renderer/color.h"

#include <charconv>
#include <string>

namespace blocksim::renderer {
namespace {

struct NamedColor {
  std::string_view name;
  Color color;
};

constexpr NamedColor kNamedColors[] = {
    {"tab:blue", {0x1f, 0x77, 0xb4}},   {"tab:orange", {0xff, 0x7f, 0x0e}},
    {"tab:green", {0x2c, 0xa0, 0x2c}},  {"tab:red", {0xd6, 0x27, 0x28}},
    {"tab:purple", {0x94, 0x67, 0xbd}}, {"tab:brown", {0x8c, 0x56, 0x4b}},
    {"tab:pink", {0xe3, 0x77, 0xc2}},   {"tab:gray", {0x7f, 0x7f, 0x7f}},
    {"tab:olive", {0xbc, 0xbd, 0x22}},  {"tab:cyan", {0x17, 0xbe, 0xcf}},
    {"tab:grey", {0x7f, 0x7f, 0x7f}},   {"black", {0x00, 0x00, 0x00}},
    {"white", {0xff, 0xff, 0xff}},      {"gray", {0x80, 0x80, 0x80}},
    {"grey", {0x80, 0x80, 0x80}},       {"red", {0xff, 0x00, 0x00}},
    {"green", {0x00, 0x80, 0x00}},      {"blue", {0x00, 0x00, 0xff}},
};

std::optional<std::uint8_t> ParseHexByte(std::string_view two_digits) {
  unsigned value = 0;
  const char* end = two_digits.data() + two_digits.size();
  const auto result = std::from_chars(two_digits.data(), end, value, 16);
  if (result.ec != std::errc{} || result.ptr != end) return std::nullopt;
  return static_cast<std::uint8_t>(value);
}

std::optional<Color> ParseHexColor(std::string_view digits) {
  if (digits.size() != 6 && digits.size() != 8) return std::nullopt;
  std::uint8_t channels[4] = {0, 0, 0, 255};
  for (std::size_t i = 0; i * 2 < digits.size(); ++i) {
    const auto byte = ParseHexByte(digits.substr(i * 2, 2));
    if (!byte) return std::nullopt;
    channels[i] = *byte;
  }
  return Color{channels[0], channels[1], channels[2], channels[3]};
}

}  // namespace

const std::array<Color, 10>& Tab10() {
  static const std::array<Color, 10> palette = [] {
    std::array<Color, 10> colors;
    for (std::size_t i = 0; i < colors.size(); ++i) colors[i] = kNamedColors[i].color;
    return colors;
  }();
  return palette;
}

std::optional<Color> ParseColor(std::string_view text) {
  if (text.starts_with('#')) return ParseHexColor(text.substr(1));
  for (const NamedColor& named : kNamedColors) {
    if (named.name == text) return named.color;
  }
  return std::nullopt;
}

}  // namespace blocksim::renderer
