#pragma once
// `run --seed N` reseeds the blocks whose seeds the diagram leaves unset. A seed the diagram sets
// stays as written (Fig. 5 gives both drives one noise_seed so that they see the same noise, the
// paper's fair comparison), so the run says which seeds --seed did not reach and what to --set
// instead, rather than let metrics.json's "seed" suggest otherwise.

#include <cstdint>
#include <string>
#include <vector>

#include "core/loader/loaded_diagram.h"

namespace blocksim {

// "blocksim: warning: ..." naming every seed in `set_seeds` and the --set names that change
// them; empty when there are none.
std::string SetSeedsWarning(const std::string& diagram, std::uint64_t seed,
                            const std::vector<DiagramSetSeed>& set_seeds);

}  // namespace blocksim
