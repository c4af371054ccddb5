#pragma once
// Helpers for the loader tests: a fresh directory per test to write diagram and model files
// into, and a check that loading fails at an exact origin with a message naming what it must.

#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "core/loader/diagram_loader.h"

namespace blocksim::loader_test {

class TestFiles {
 public:
  // Empties and creates a directory named after the running test.
  TestFiles();
  const std::string& dir() const { return dir_; }
  // Writes `text` to dir/relative (creating folders) and returns that path.
  std::string Write(const std::string& relative, const std::string& text) const;

 private:
  std::string dir_;
};

// The source tree (BLOCKSIM_SOURCE_DIR, or the working directory, which ctest sets to it).
std::string SourceDir();

// Loads `path` with the test registry.
LoadedFile Load(const std::string& path, const LoadOptions& options = {});

// Passes when `action` throws a blocksim::Error whose origin is exactly `origin` and whose
// message contains every fragment.
testing::AssertionResult FailsAt(const std::function<void()>& action, const std::string& origin,
                                 const std::vector<std::string>& fragments);

}  // namespace blocksim::loader_test
