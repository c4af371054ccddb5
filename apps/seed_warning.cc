#include "apps/seed_warning.h"

#include <algorithm>

#include "core/base/join_names.h"

namespace blocksim {

std::string SetSeedsWarning(const std::string& diagram, std::uint64_t seed,
                            const std::vector<DiagramSetSeed>& set_seeds) {
  if (set_seeds.empty()) return "";
  std::vector<std::string> parameters, sets;
  for (const DiagramSetSeed& set_seed : set_seeds) {
    parameters.push_back(set_seed.parameter);
    const std::string set = "--set " + set_seed.set_name + "=N";
    if (std::find(sets.begin(), sets.end(), set) == sets.end()) sets.push_back(set);
  }
  return "blocksim: warning: " + diagram + ": --seed " + std::to_string(seed) +
         " does not change the seeds the diagram sets: " + JoinNames(parameters) +
         " (change them with " + JoinNames(sets) + ")";
}

}  // namespace blocksim
