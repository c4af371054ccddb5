#include "core/parameter_rule.h"

#include <algorithm>
#include <cmath>

#include "core/base/errors.h"
#include "core/base/join_names.h"
#include "core/base/numbers.h"
#include "core/parameter_table.h"

namespace blocksim {

ParameterRule Finite() {
  return {[](double v) { return std::isfinite(v); }, {}, "must be finite"};
}

ParameterRule NotNan() {
  return {[](double v) { return !std::isnan(v); }, {}, "must be a number (not NaN)"};
}

ParameterRule Positive() {
  return {[](double v) { return v > 0 && std::isfinite(v); }, {}, "must be positive and finite"};
}

ParameterRule NonNegative() {
  return {
      [](double v) { return v >= 0 && std::isfinite(v); }, {}, "must be non-negative and finite"};
}

ParameterRule NonZero() {
  return {[](double v) { return v != 0 && std::isfinite(v); }, {}, "must be finite and not 0"};
}

ParameterRule AtLeast(double minimum) {
  return {[minimum](double v) { return v >= minimum && std::isfinite(v); },
          {},
          "must be at least " + FormatNumber(minimum)};
}

ParameterRule InRange(double low, double high) {
  return {[low, high](double v) { return v >= low && v <= high; },
          {},
          "must be from " + FormatNumber(low) + " to " + FormatNumber(high)};
}

ParameterRule PortWidth() {
  return {[](double v) { return v >= 1 && v <= kMaxPortWidth; },
          {},
          "must be at least 1 and at most " + std::to_string(kMaxPortWidth)};
}

ParameterRule PortCount() {
  return {[](double v) { return v >= 1 && v <= kMaxPortCount; },
          {},
          "must be at least 1 and at most " + std::to_string(kMaxPortCount)};
}

ParameterRule OneOf(std::vector<std::string> choices) {
  std::vector<std::string> quoted;
  for (const std::string& choice : choices) quoted.push_back('"' + choice + '"');
  return {{},
          [choices = std::move(choices)](const std::string& text) {
            return std::find(choices.begin(), choices.end(), text) != choices.end();
          },
          "must be one of " + JoinNames(quoted)};
}

ParameterRule AnyText() { return {}; }

void FailParameter(const std::string& type, const std::string& name, const std::string& rule) {
  throw ParameterError(name, "parameter '" + name + "' of " + type + " " + rule);
}

void FailParameterRule(const std::string& block_type, const std::string& name,
                       const std::string& statement, const ParameterValue& value) {
  FailParameter(block_type, name, statement + ", got " + ToString(value));
}

}  // namespace blocksim
