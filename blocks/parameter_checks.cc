#include "blocks/parameter_checks.h"

#include <cmath>

#include "core/base/numbers.h"

namespace blocksim {

void CheckSize(const std::string& type, const std::string& name, std::size_t actual,
               std::size_t expected, const std::string& why) {
  if (actual != expected) {
    FailParameter(type, name,
                  "needs " + std::to_string(expected) + " values (" + why + "), got " +
                      std::to_string(actual));
  }
}

std::vector<int> CheckWidths(const std::string& type, std::vector<int> widths,
                             const std::string& name) {
  if (widths.empty()) FailParameter(type, name, "must list at least one width, got none");
  for (int width : widths) {
    if (!PortWidth().Holds(width)) {
      FailParameter(type, name,
                    "must hold widths of at least 1 and at most " + std::to_string(kMaxPortWidth) +
                        ", got " + std::to_string(width));
    }
  }
  return widths;
}

std::vector<int> ToIntegers(const std::string& type, const std::vector<double>& values,
                            const std::string& name) {
  std::vector<int> integers;
  for (double value : values) {
    if (std::floor(value) != value || std::abs(value) > 1e9) {
      FailParameter(type, name, "must hold whole numbers, got " + FormatNumber(value));
    }
    integers.push_back(static_cast<int>(value));
  }
  return integers;
}

Eigen::VectorXd ToEigen(const std::vector<double>& values) {
  return Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

Eigen::VectorXd CheckNonEmpty(const std::string& type, Eigen::VectorXd values,
                              const std::string& name) {
  if (values.size() == 0) FailParameter(type, name, "must have at least one element, got none");
  return values;
}

Eigen::VectorXd BroadcastInitial(const std::string& type, const Eigen::VectorXd& values, int size,
                                 const std::string& name) {
  if (values.size() == 1) return Eigen::VectorXd::Constant(size, values[0]);
  if (values.size() != size) {
    FailParameter(type, name,
                  "must have 1 element or " + std::to_string(size) + " (one per element), got " +
                      std::to_string(values.size()));
  }
  return values;
}

std::vector<double> ParseOperators(const std::string& type, const std::string& text, char positive,
                                   char negative, const std::string& name) {
  const std::string allowed = std::string("'") + positive + "' or '" + negative + "'";
  if (text.empty()) {
    FailParameter(type, name, "must have one " + allowed + " per input, got \"\"");
  }
  std::vector<double> factors;
  for (char c : text) {
    if (c != positive && c != negative) {
      FailParameter(type, name, "may hold only " + allowed + ", got \"" + text + "\"");
    }
    factors.push_back(c == positive ? 1.0 : -1.0);
  }
  return factors;
}

}  // namespace blocksim
