#include "apps/key_parameters.h"

#include <algorithm>
#include <charconv>
#include <cstdint>

namespace blocksim {
namespace {

constexpr int kSignificantDigits = 4;
constexpr size_t kVectorElementsShown = 4;

// std::to_chars, unlike printf, ignores the locale: labels always use a decimal point.
std::string ShortNumber(double value) {
  char text[32];
  const auto end =
      std::to_chars(text, text + sizeof text, value, std::chars_format::general, kSignificantDigits)
          .ptr;
  return std::string(text, end);
}

std::string WholeNumber(double value) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, value, std::chars_format::fixed, 0).ptr;
  return std::string(text, end);
}

}  // namespace

std::string ShortValue(const ParameterValue& value, ParameterKind kind) {
  if (const double* number = std::get_if<double>(&value)) {
    return kind == ParameterKind::kInteger ? WholeNumber(*number) : ShortNumber(*number);
  }
  if (const auto* vector = std::get_if<std::vector<double>>(&value)) {
    std::string text = "[";
    for (size_t i = 0; i < std::min(vector->size(), kVectorElementsShown); ++i) {
      text += (i ? " " : "") + ShortNumber((*vector)[i]);
    }
    return text + (vector->size() > kVectorElementsShown ? " ...]" : "]");
  }
  if (const auto* seed = std::get_if<std::uint64_t>(&value)) return std::to_string(*seed);
  return std::get<std::string>(value);
}

std::vector<std::string> KeyParameters(const Parameters& given, const BlockType& type, int limit) {
  std::vector<std::string> lines;
  int left_out = 0;
  for (const auto& [name, value] : given.entries()) {
    const ParameterSpec* spec = type.FindParameter(name);
    if (spec && spec->default_value == value) continue;
    if (static_cast<int>(lines.size()) == limit) {
      ++left_out;
      continue;
    }
    lines.push_back(name + "=" + ShortValue(value, spec ? spec->kind : ParameterKind::kNumber));
  }
  if (left_out > 0) lines.push_back("+" + std::to_string(left_out) + " more");
  return lines;
}

}  // namespace blocksim
