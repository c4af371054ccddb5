#pragma once
// Where a test finds the project's files, and reading one whole.

#include <string>

namespace blocksim::test_support {

// The source tree: BLOCKSIM_SOURCE_DIR (ctest sets it), else the working directory.
std::string SourceDir();

// The bytes of `path`, or "" when it cannot be read.
std::string ReadFile(const std::string& path);

}  // namespace blocksim::test_support
