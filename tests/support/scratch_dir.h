#pragma once
// A fresh, empty directory for the running test, removed when the test ends. Its name holds
// the test's name and the process id, because ctest runs tests in parallel processes.

#include <filesystem>
#include <string>

namespace blocksim::test_support {

class ScratchDir {
 public:
  ScratchDir();
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  std::string path() const { return path_.string(); }

  // Writes `text` to `relative` inside the directory (creating folders); returns its path.
  std::string Write(const std::string& relative, const std::string& text) const;

 private:
  std::filesystem::path path_;
};

}  // namespace blocksim::test_support
