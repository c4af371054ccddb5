#include "blocks/parameter_rules.h"

#include <cmath>

#include "blocks/parameter_checks.h"
#include "core/numbers.h"

namespace blocksim {

double ParameterRules::Positive(const std::string& name, double value) const {
  if (!(value > 0) || !std::isfinite(value)) {
    Fail(name, "must be positive and finite, got " + FormatNumber(value));
  }
  return value;
}

double ParameterRules::NonNegative(const std::string& name, double value) const {
  if (!(value >= 0) || !std::isfinite(value)) {
    Fail(name, "must be zero or positive and finite, got " + FormatNumber(value));
  }
  return value;
}

double ParameterRules::Finite(const std::string& name, double value) const {
  if (!std::isfinite(value)) Fail(name, "must be finite, got " + FormatNumber(value));
  return value;
}

double ParameterRules::NonZero(const std::string& name, double value) const {
  if (value == 0 || !std::isfinite(value)) {
    Fail(name, "must be finite and not zero, got " + FormatNumber(value));
  }
  return value;
}

double ParameterRules::InRange(const std::string& name, double value, double low,
                               double high) const {
  if (!(value >= low && value <= high)) {
    Fail(name, "must lie in [" + FormatNumber(low) + ", " + FormatNumber(high) + "], got " +
                   FormatNumber(value));
  }
  return value;
}

int ParameterRules::AtLeast(const std::string& name, int value, int minimum) const {
  if (value < minimum) {
    Fail(name, "must be at least " + std::to_string(minimum) + ", got " + std::to_string(value));
  }
  return value;
}

void ParameterRules::Size(const std::string& name, std::size_t actual, std::size_t expected,
                          const std::string& why) const {
  if (actual != expected) {
    Fail(name, "needs " + std::to_string(expected) + " values (" + why + "), got " +
                   std::to_string(actual));
  }
}

void ParameterRules::Fail(const std::string& name, const std::string& rule) const {
  FailParameter(block_type_, name, rule);
}

}  // namespace blocksim
