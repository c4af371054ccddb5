#include "blocks/tables/breakpoints.h"

#include <algorithm>

#include "core/base/numbers.h"
#include "core/parameter_rule.h"

namespace blocksim {

const std::vector<std::string>& BeyondChoices() {
  static const std::vector<std::string> choices = {"clip", "extrapolate"};
  return choices;
}

Bracket Locate(const std::vector<double>& breakpoints, double x, bool extrapolate) {
  const auto last = static_cast<int>(breakpoints.size()) - 2;
  const int index = std::clamp(HeldIndex(breakpoints, x), 0, last);
  const double x0 = breakpoints[index];
  const double fraction = (x - x0) / (breakpoints[index + 1] - x0);
  return {index, extrapolate ? fraction : std::clamp(fraction, 0.0, 1.0)};
}

int HeldIndex(const std::vector<double>& breakpoints, double x) {
  const auto above = std::upper_bound(breakpoints.begin(), breakpoints.end(), x);
  return std::max(0, static_cast<int>(above - breakpoints.begin()) - 1);
}

void CheckBreakpoints(const std::string& type, const std::string& name,
                      const std::vector<double>& breakpoints) {
  if (breakpoints.size() < 2) {
    FailParameter(type, name,
                  "needs at least 2 breakpoints, got " + std::to_string(breakpoints.size()));
  }
  for (size_t i = 1; i < breakpoints.size(); ++i) {
    if (!(breakpoints[i] > breakpoints[i - 1])) {
      FailParameter(type, name,
                    "must increase strictly, got " + FormatNumber(breakpoints[i - 1]) + " then " +
                        FormatNumber(breakpoints[i]) + " (elements " + std::to_string(i) + " and " +
                        std::to_string(i + 1) + ")");
    }
  }
}

}  // namespace blocksim
