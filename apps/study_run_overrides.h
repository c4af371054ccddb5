#pragma once
// What makes a load of a study's diagram run one of its runs: each varied value as an override
// in its shortest round-trip text (FormatNumber), so that the loader reads back the very double
// the study drew, each seed parameter as its decimal seed (below 2^53, exact as a parameter),
// and the run seed as LoadOptions::seed. A sweep and `blocksim run --study --index` both load
// runs through these, which is what makes a lone run equal its row of runs.csv.

#include <string>
#include <utility>
#include <vector>

#include "core/loader/loaded_diagram.h"
#include "core/study/study_runs.h"

namespace blocksim {

std::vector<std::pair<std::string, std::string>> StudyRunOverrides(const RunPoint& point);

// `user` with `point`'s overrides before its own, so that a --set given with the run still wins,
// and `point`'s run seed unless `user` has a seed.
LoadOptions StudyRunLoadOptions(const RunPoint& point, LoadOptions user);

}  // namespace blocksim
