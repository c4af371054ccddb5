#pragma once
// The folders commands write their results into.

#include <filesystem>

namespace blocksim {

// Creates `dir` and its parents if missing; throws Error naming `dir` when it cannot.
void CreateOutputDirectory(const std::filesystem::path& dir);

}  // namespace blocksim
