#pragma once
// `blocksim completion bash`: a bash completion script, written from the command line's own
// definition so that it never lags behind it. It completes the commands, each command's options,
// the solver names after --solver, and file names elsewhere. Load it with
//   source <(blocksim completion bash)

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace blocksim {

// `solvers` are the values offered after --solver.
std::string BashCompletion(const CLI::App& app, const std::vector<std::string>& solvers);

}  // namespace blocksim
