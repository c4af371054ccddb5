#include "tests/loader/loader_test_util.h"

#include "tests/loader/test_blocks.h"

namespace blocksim::loader_test {

LoadedFile Load(const std::string& path, const LoadOptions& options) {
  return LoadDiagram(path, TestRegistry(), options);
}

testing::AssertionResult LoadFailureTest::LoadFailsAt(
    const std::string& text, const std::string& line_column,
    const std::vector<std::string>& fragments) const {
  const std::string path = files_.Write("d.xml", text);
  return test_support::FailsAt([&] { Load(path); }, path + ":" + line_column, fragments);
}

}  // namespace blocksim::loader_test
