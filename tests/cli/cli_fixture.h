#pragma once
// Drives the whole command line in-process, as `blocksim ARGS...` would, and gives the test
// diagrams in tests/cli/data and a scratch directory.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "apps/cli.h"
#include "tests/support/scratch_dir.h"
#include "tests/support/source_tree.h"

namespace blocksim {

struct CliResult {
  int code = -1;
  std::string out;
  std::string err;
};

inline CliResult Cli(const std::vector<std::string>& args, Terminal terminal = {}) {
  std::ostringstream out, err;
  const int code = RunBlocksim(args, out, err, terminal);
  return {code, out.str(), err.str()};
}

inline std::string DataFile(const std::string& name) {
  return test_support::SourceDir() + "/tests/cli/data/" + name;
}

// Every file under `dir`, relative to it, sorted.
inline std::vector<std::string> FilesUnder(const std::string& dir) {
  std::vector<std::string> files;
  if (!std::filesystem::exists(dir)) return files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
    if (entry.is_regular_file()) {
      files.push_back(std::filesystem::relative(entry.path(), dir).string());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace blocksim
