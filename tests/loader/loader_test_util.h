#pragma once
// Helpers for the loader tests: the shared test support (a scratch directory, the file:line:col
// error check), loading with the test registry, and a fixture for diagrams that must not load.

#include <string>
#include <vector>

#include "core/loader/diagram_loader.h"
#include "tests/support/error_expectations.h"
#include "tests/support/scratch_dir.h"
#include "tests/support/source_tree.h"

namespace blocksim::loader_test {

// Loads `path` with the test registry.
LoadedFile Load(const std::string& path, const LoadOptions& options = {});

// A test of diagrams the loader must refuse, written into a scratch directory.
class LoadFailureTest : public testing::Test {
 protected:
  // Writes `text` as d.xml and checks that loading it fails at d.xml:`line_column` with a
  // message holding every fragment.
  testing::AssertionResult LoadFailsAt(const std::string& text, const std::string& line_column,
                                       const std::vector<std::string>& fragments) const;

  test_support::ScratchDir files_;
};

}  // namespace blocksim::loader_test
