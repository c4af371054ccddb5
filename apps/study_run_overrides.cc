#include "apps/study_run_overrides.h"

#include "core/base/numbers.h"

namespace blocksim {

std::vector<std::pair<std::string, std::string>> StudyRunOverrides(const RunPoint& point) {
  std::vector<std::pair<std::string, std::string>> overrides;
  for (const auto& [name, value] : point.values) overrides.emplace_back(name, FormatNumber(value));
  for (const auto& [name, seed] : point.seeds) overrides.emplace_back(name, std::to_string(seed));
  return overrides;
}

LoadOptions StudyRunLoadOptions(const RunPoint& point, LoadOptions user) {
  std::vector<std::pair<std::string, std::string>> overrides = StudyRunOverrides(point);
  overrides.insert(overrides.end(), user.overrides.begin(), user.overrides.end());
  user.overrides = std::move(overrides);
  if (!user.seed) user.seed = point.run_seed;
  return user;
}

}  // namespace blocksim
