#include "tests/support/source_tree.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace blocksim::test_support {

std::string SourceDir() {
  const char* dir = std::getenv("BLOCKSIM_SOURCE_DIR");
  return dir ? dir : std::filesystem::current_path().string();
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace blocksim::test_support
