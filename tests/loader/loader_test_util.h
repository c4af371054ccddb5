#pragma once
// Helpers for the loader tests: the shared test support (a scratch directory, the file:line:col
// error check) and loading with the test registry.

#include <string>

#include "core/loader/diagram_loader.h"
#include "tests/support/error_expectations.h"
#include "tests/support/scratch_dir.h"
#include "tests/support/source_tree.h"

namespace blocksim::loader_test {

// Loads `path` with the test registry.
LoadedFile Load(const std::string& path, const LoadOptions& options = {});

}  // namespace blocksim::loader_test
