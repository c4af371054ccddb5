#include "tests/loader/loader_test_util.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "tests/loader/test_blocks.h"

namespace blocksim::loader_test {

TestFiles::TestFiles() {
  const testing::TestInfo* test = testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "blocksim_loader" /
                                    (std::string(test->test_suite_name()) + "." + test->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  dir_ = dir.string();
}

std::string TestFiles::Write(const std::string& relative, const std::string& text) const {
  const std::filesystem::path path = std::filesystem::path(dir_) / relative;
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

std::string SourceDir() {
  const char* dir = std::getenv("BLOCKSIM_SOURCE_DIR");
  return dir ? dir : std::filesystem::current_path().string();
}

LoadedFile Load(const std::string& path, const LoadOptions& options) {
  return LoadDiagram(path, TestRegistry(), options);
}

testing::AssertionResult FailsAt(const std::function<void()>& action, const std::string& origin,
                                 const std::vector<std::string>& fragments) {
  try {
    action();
  } catch (const Error& e) {
    if (e.origin().where != origin) {
      return testing::AssertionFailure() << "origin '" << e.origin().where << "', expected '"
                                         << origin << "'; message: " << e.what();
    }
    for (const std::string& fragment : fragments) {
      if (e.message().find(fragment) == std::string::npos) {
        return testing::AssertionFailure() << "message lacks \"" << fragment << "\": " << e.what();
      }
    }
    return testing::AssertionSuccess() << e.what();
  }
  return testing::AssertionFailure() << "no error";
}

}  // namespace blocksim::loader_test
