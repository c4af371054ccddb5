#pragma once
// What sweep and merge print. To stdout, unless quiet, one line of results and one of time:
//   omega0_sweep: 24 runs, 1 failed -> out/omega0_sweep/
//   omega0_sweep: runs 8 to 15 of 24, 0 failed -> out/omega0_sweep/shard-1-of-3/
//   omega0_sweep: 5 of 24 runs finished (interrupted), 0 failed -> out/omega0_sweep/
//   wall time 6.12 s, 2 threads
// and to stderr, when runs failed, the first failure (all are in runs.csv):
//   blocksim: 1 of 24 runs failed; the first, run 7: fig4.xml:3:1: error: ...
// The wall time goes to the terminal only: no result file holds it, so that results do not
// depend on the machine.

#include <filesystem>
#include <ostream>
#include <string>

#include "apps/sweep_results.h"

namespace blocksim {

void ReportSweep(const SweepResults& results, const std::filesystem::path& dir, bool quiet,
                 std::ostream& out, std::ostream& err);

// "wall time 6.12 s, 2 threads" (the threads left out when `threads` is 0).
std::string WallTimeLine(double seconds, int threads);

}  // namespace blocksim
