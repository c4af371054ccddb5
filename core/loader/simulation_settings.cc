#include "core/loader/simulation_settings.h"

#include <algorithm>
#include <cmath>
#include <string_view>

#include "core/base/join_names.h"
#include "core/base/numbers.h"

namespace blocksim {
namespace {

enum class Range { kAny, kNonNegative, kPositive };

struct NumericSetting {
  std::string_view attribute;
  double SimulatorConfig::*member;
  Range range;
};

// Every attribute of <simulation> but solver and seed (the spec parser admits no other).
constexpr NumericSetting kSettings[] = {
    {"start", &SimulatorConfig::start, Range::kAny},
    {"stop", &SimulatorConfig::stop, Range::kAny},
    {"step", &SimulatorConfig::step, Range::kPositive},
    {"rtol", &SimulatorConfig::rtol, Range::kPositive},
    {"atol", &SimulatorConfig::atol, Range::kPositive},
    {"max-step", &SimulatorConfig::max_step, Range::kNonNegative},        // 0: auto, inf: no limit
    {"output-step", &SimulatorConfig::output_step, Range::kNonNegative},  // 0: every step
    {"event-tolerance", &SimulatorConfig::event_tolerance, Range::kPositive},
};

std::string Describe(std::string_view attribute) {
  return "attribute '" + std::string(attribute) + "' of <simulation>";
}

}  // namespace

SimulatorConfig ReadSimulation(const SimulationSpec& spec, const Scope& scope) {
  SimulatorConfig config;
  for (const Argument& setting : spec.settings) {
    if (setting.name == "solver") {
      const std::vector<std::string>& names = SolverNames();
      if (std::find(names.begin(), names.end(), setting.text) == names.end()) {
        throw Error(spec.origin, Describe("solver") + ": unknown solver '" + setting.text +
                                     "' (solvers: " + JoinNames(names) + ")");
      }
      config.solver = setting.text;
      continue;
    }
    const NumericSetting& rule =
        *std::find_if(std::begin(kSettings), std::end(kSettings),
                      [&](const NumericSetting& s) { return s.attribute == setting.name; });
    const double value = EvaluateNumber(setting.text, scope, spec.origin, Describe(rule.attribute));
    // Only a step limit may be infinite (no limit); an infinite time or tolerance is a mistake.
    if (std::isinf(value) && rule.member != &SimulatorConfig::max_step) {
      throw Error(spec.origin,
                  Describe(rule.attribute) + " must be finite, got " + FormatNumber(value));
    }
    if ((rule.range == Range::kPositive && value <= 0) ||
        (rule.range == Range::kNonNegative && value < 0)) {
      throw Error(spec.origin, Describe(rule.attribute) + " must be " +
                                   (rule.range == Range::kPositive ? "positive" : "at least 0") +
                                   ", got " + FormatNumber(value));
    }
    config.*rule.member = value;
  }
  if (!(config.stop > config.start)) {
    throw Error(spec.origin, "<simulation> stop (" + FormatNumber(config.stop) +
                                 ") must be after start (" + FormatNumber(config.start) + ")");
  }
  return config;
}

}  // namespace blocksim
