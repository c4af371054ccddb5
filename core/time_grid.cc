#include "core/time_grid.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

#include "core/base/numbers.h"

namespace blocksim {
namespace {

constexpr std::int64_t kExactIntegers = std::int64_t{1} << 53;  // doubles hold every integer below
constexpr int kExactPowersOfTen = 22;                           // 10^22 is the last exact double

// A double as digits * 10^-places, from its shortest round-trip text ("1e-04": 1 and 4).
struct Decimal {
  std::int64_t digits = 0;
  int places = 0;
};

std::optional<Decimal> ShortDecimal(double value) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, value, std::chars_format::scientific);
  if (end.ec != std::errc()) return std::nullopt;
  Decimal decimal;
  const char* c = text;
  const bool negative = *c == '-';
  if (negative) ++c;
  int fraction_digits = 0;
  bool in_fraction = false;
  for (; c < end.ptr && *c != 'e'; ++c) {
    if (*c == '.') {
      in_fraction = true;
      continue;
    }
    decimal.digits = decimal.digits * 10 + (*c - '0');
    fraction_digits += in_fraction ? 1 : 0;
  }
  int exponent = 0;
  if (c < end.ptr) std::from_chars(c + 1 + (c[1] == '+'), end.ptr, exponent);
  decimal.places = fraction_digits - exponent;
  // A whole number with trailing zeros (1e+02): its digits scaled up to places 0.
  for (; decimal.places < 0; ++decimal.places) {
    if (decimal.digits > kExactIntegers / 10) return std::nullopt;
    decimal.digits *= 10;
  }
  if (negative) decimal.digits = -decimal.digits;
  return decimal;
}

// `decimal` with `places` places, if that stays an exact integer.
std::optional<std::int64_t> Scaled(Decimal decimal, int places) {
  std::int64_t digits = decimal.digits;
  for (int p = decimal.places; p < places; ++p) {
    if (std::abs(digits) > kExactIntegers / 10) return std::nullopt;
    digits *= 10;
  }
  return digits;
}

}  // namespace

TimeGrid::TimeGrid(double start, double step) : start_(start), step_(step) {
  const std::optional<Decimal> start_decimal = ShortDecimal(start);
  const std::optional<Decimal> step_decimal = ShortDecimal(step);
  if (!start_decimal || !step_decimal) return;
  const int places = std::max(start == 0 ? 0 : start_decimal->places, step_decimal->places);
  if (places > kExactPowersOfTen) return;
  const std::optional<std::int64_t> scaled_start = Scaled(*start_decimal, places);
  const std::optional<std::int64_t> scaled_step = Scaled(*step_decimal, places);
  if (!scaled_start || !scaled_step) return;
  scaled_start_ = *scaled_start;
  scaled_step_ = *scaled_step;
  scale_ = std::pow(10.0, places);
  exact_indices_ = kExactIntegers / std::max<std::int64_t>(scaled_step_, 1);
}

double TimeGrid::At(std::int64_t k) const {
  if (scale_ > 0 && std::abs(k) < exact_indices_) {
    const std::int64_t scaled = scaled_start_ + k * scaled_step_;
    if (std::abs(scaled) < kExactIntegers) return static_cast<double>(scaled) / scale_;
  }
  return std::fma(static_cast<double>(k), step_, start_);
}

std::int64_t TimeGrid::IndexAtOrBefore(double time) const {
  // The quotient is within a few units of k; the grid times themselves decide.
  auto k = static_cast<std::int64_t>(std::floor((time - start_) / step_));
  while (At(k) > time) --k;
  while (At(k + 1) <= time) ++k;
  return k;
}

double TimeResolution(double start, double stop) {
  return 1e3 * std::numeric_limits<double>::epsilon() *
         std::max({1.0, std::abs(start), std::abs(stop)});
}

std::string DescribeTimeResolution(double start, double stop) {
  char resolution[32];
  std::snprintf(resolution, sizeof resolution, "%.3g", TimeResolution(start, stop));
  return std::string(resolution) +
         " s at t = " + FormatNumber(std::max(std::abs(start), std::abs(stop))) +
         " (1000 units in the last place)";
}

}  // namespace blocksim
