#include "renderer/ticks.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

namespace blocksim::renderer {
namespace {

constexpr char kMinus[] = "\u2212";
constexpr const char* kSuperscriptDigits[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};

// k * 10^e as the double nearest the decimal value: powers of ten up to 1e22 are exact doubles,
// and a division by an exact power of ten is correctly rounded.
double TimesPowerOfTen(double k, int e) {
  return e >= 0 ? k * std::pow(10.0, e) : k / std::pow(10.0, -e);
}

std::string FixedText(double value, int decimals) {
  char buffer[64];
  const auto result =
      std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, decimals);
  std::string text(buffer, result.ptr);
  if (text.starts_with('-')) {
    // A value that rounds to zero prints as "-0.0": zero has no sign on an axis.
    if (text.find_first_not_of("-0.") == std::string::npos) return text.substr(1);
    text.replace(0, 1, kMinus);
  }
  return text;
}

std::string PowerOfTenText(int exponent) {
  std::string text = "×10";
  if (exponent < 0) text += "⁻";
  for (char digit : std::to_string(std::abs(exponent))) text += kSuperscriptDigits[digit - '0'];
  return text;
}

}  // namespace

TickSet ComputeTicks(double lo, double hi, int max_intervals) {
  if (!(std::isfinite(lo) && std::isfinite(hi) && lo < hi) || max_intervals < 1) {
    throw std::invalid_argument("ComputeTicks needs finite lo < hi and max_intervals >= 1");
  }
  double raw_step = (hi - lo) / max_intervals;
  // hi - lo overflows for limits such as -1e308 1e308; halved first, it cannot.
  if (std::isinf(raw_step)) raw_step = (hi / 2 - lo / 2) / max_intervals * 2;
  // Clamped to the exponents whose steps m * 10^e doubles hold: a raw step that underflows to 0
  // (limits a few subnormals apart) takes the smallest, one that is still infinite (a single
  // interval over more than the largest double) ends at 1e308 through the mantissa search.
  const double log_step = raw_step > 0 ? std::floor(std::log10(raw_step)) : -307;
  int exponent = static_cast<int>(std::clamp(log_step, -307.0, 307.0));
  double mantissa = 10;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (TimesPowerOfTen(m, exponent) >= raw_step * (1 - 1e-12)) {
      mantissa = m;
      break;
    }
  }
  if (mantissa == 10) {
    mantissa = 1;
    ++exponent;
  }
  TickSet ticks;
  ticks.step = TimesPowerOfTen(mantissa, exponent);
  // A tick a rounding error beyond a limit still belongs to the axis.
  const double first_k = std::ceil(lo / ticks.step - 1e-9);
  const double last_k = std::floor(hi / ticks.step + 1e-9);
  // Bounded by the interval count, so that limits too close for doubles to tell apart cannot
  // make the loop run away.
  const int count = static_cast<int>(std::min(last_k - first_k, max_intervals + 1.0)) + 1;
  for (int i = 0; i < count; ++i) {
    ticks.values.push_back(TimesPowerOfTen((first_k + i) * mantissa, exponent));
  }

  int shift = 0;  // labels show value / 10^shift
  // A lone zero tick is scaled as a tick one step away would be, so that its label never needs
  // more decimals than the step has digits (hundreds, for a range within 1e-300 of zero).
  const double largest = std::max({std::abs(first_k), std::abs(last_k), 1.0}) * ticks.step;
  const int magnitude = static_cast<int>(std::floor(std::log10(largest)));
  if (magnitude < -4 || magnitude >= 5) {
    shift = magnitude;
    ticks.multiplier = PowerOfTenText(magnitude);
  }
  const int decimals = std::max(0, shift - exponent + (mantissa == 2.5 ? 1 : 0));
  for (int i = 0; i < count; ++i) {
    ticks.labels.push_back(
        FixedText(TimesPowerOfTen((first_k + i) * mantissa, exponent - shift), decimals));
  }
  return ticks;
}

int MaxTickIntervals(double length, double spacing) {
  if (!(spacing > 0)) return 1;
  return std::clamp(static_cast<int>(length / spacing), 1, 9);
}

}  // namespace blocksim::renderer
