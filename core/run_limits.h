#pragma once
// The size of a run, known before it starts: a fixed-step solver takes (stop - start) / step
// steps, and a log on an output grid keeps (stop - start) / output-step + 1 rows of every signal.
// A typo (stop="1e12", output-step="1e-300") would otherwise run for days or exhaust memory
// without a word, so a run above a limit is refused before it starts, with the numbers and the
// flag that raises the limit. The defaults leave the paper's runs (Fig. 4: 1e5 steps, 1e4 rows)
// a thousandfold room.

#include "core/base/errors.h"
#include "core/simulator_config.h"

namespace blocksim {

struct RunLimits {
  double max_steps = 1e8;     // --max-steps
  double max_log_rows = 1e7;  // --max-log-rows
};

// What `config` will take; 0 where it is not known in advance (an adaptive solver chooses its
// steps, and without an output grid logs one row per step).
struct RunSize {
  double steps = 0;
  double log_rows = 0;
};

RunSize PlannedRunSize(const SimulatorConfig& config);

// Throws Error at `origin` when the planned size of `config` is above `limits`.
void CheckRunLimits(const SimulatorConfig& config, const RunLimits& limits, const Origin& origin);

}  // namespace blocksim
