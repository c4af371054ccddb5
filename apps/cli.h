#pragma once
// The `blocksim` command line: subcommands run, validate, blocks, plot, draw, report, sweep and
// merge (CLI11).
// Exit codes: 0 success, 1 a diagram, run or file error, 2 a usage error; a sweep stopped by a
// signal, 128 + its number.

#include <ostream>
#include <string>
#include <vector>

namespace blocksim {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitUsage = 2;

struct Terminal {
  bool stderr_is_terminal = false;  // draw a progress bar on stderr
};

// `args` excludes the program name. Results go to `out`, errors (and the progress bar) to `err`.
// Never throws: every error becomes a message and an exit code.
int RunBlocksim(const std::vector<std::string>& args, std::ostream& out, std::ostream& err,
                Terminal terminal = {});

}  // namespace blocksim
