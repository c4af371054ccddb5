#include "tests/loader/loader_test_util.h"

#include "tests/loader/test_blocks.h"

namespace blocksim::loader_test {

LoadedFile Load(const std::string& path, const LoadOptions& options) {
  return LoadDiagram(path, TestRegistry(), options);
}

}  // namespace blocksim::loader_test
