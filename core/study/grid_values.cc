#include "core/study/grid_values.h"

#include <cmath>

#include "core/base/errors.h"
#include "core/base/numbers.h"
#include "core/study/study_definition.h"

namespace blocksim {
namespace {

std::optional<std::string> CheckRange(double start, double stop, int count) {
  if (!std::isfinite(start) || !std::isfinite(stop)) {
    return "needs finite ends, got " + FormatNumber(start) + " and " + FormatNumber(stop);
  }
  if (start == stop) return "needs two different ends, got " + FormatNumber(start) + " twice";
  if (count < 2) return "needs a count of at least 2 (both ends), got " + std::to_string(count);
  if (count > kMaxRuns) {
    return "has a count of " + std::to_string(count) + ", more than the limit of " +
           std::to_string(kMaxRuns) + " runs";
  }
  return std::nullopt;
}

// The ends exactly as written, `value(i)` in between.
template <class Value>
std::vector<double> Axis(double start, double stop, int count, Value value) {
  std::vector<double> values(count);
  values[0] = start;
  for (int i = 1; i + 1 < count; ++i) values[i] = value(i);
  values[count - 1] = stop;
  return values;
}

}  // namespace

std::optional<std::string> CheckLinspace(double start, double stop, int count) {
  return CheckRange(start, stop, count);
}

std::optional<std::string> CheckLogspace(double start, double stop, int count) {
  if (const auto problem = CheckRange(start, stop, count)) return problem;
  if (!(start > 0) || !(stop > 0)) {
    return "needs positive ends, got " + FormatNumber(start) + " and " + FormatNumber(stop);
  }
  return std::nullopt;
}

std::vector<double> Linspace(double start, double stop, int count) {
  if (const auto problem = CheckLinspace(start, stop, count))
    throw Error({}, "linspace " + *problem);
  const double span = stop - start;
  return Axis(start, stop, count, [&](int i) { return start + (span * i) / (count - 1); });
}

std::vector<double> Logspace(double start, double stop, int count) {
  if (const auto problem = CheckLogspace(start, stop, count))
    throw Error({}, "logspace " + *problem);
  return Axis(start, stop, count, [&, low = std::log10(start), high = std::log10(stop)](int i) {
    return std::pow(10.0, low + ((high - low) * i) / (count - 1));
  });
}

}  // namespace blocksim
