#include "tests/support/mapped_libraries.h"

#include <fstream>

namespace blocksim::test_support {

bool LibraryMapped(const std::string& name) {
  std::ifstream maps("/proc/self/maps");
  std::string line;
  while (std::getline(maps, line)) {
    if (line.find(name) != std::string::npos) return true;
  }
  return false;
}

}  // namespace blocksim::test_support
