#include "tests/study/study_file_util.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "core/loader/study_parser.h"
#include "core/loader/xml_source.h"

namespace blocksim::study_test {

StudyFiles::StudyFiles() {
  const testing::TestInfo* test = testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "blocksim_study" /
                                    (std::string(test->test_suite_name()) + "." + test->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  dir_ = dir.string();
  Write("d.xml", "<diagram/>");
}

std::string StudyFiles::Write(const std::string& relative, const std::string& text) const {
  const std::filesystem::path path = std::filesystem::path(dir_) / relative;
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

StudySpec StudyFiles::Parse(const std::string& text) const {
  return ParseStudy(XmlSource::Read(Write("s.xml", text)));
}

testing::AssertionResult StudyFiles::FailsAt(const std::string& text,
                                             const std::string& line_column,
                                             const std::vector<std::string>& fragments) const {
  const std::string origin = dir_ + "/s.xml:" + line_column;
  try {
    Parse(text);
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

std::string SourceDir() {
  const char* dir = std::getenv("BLOCKSIM_SOURCE_DIR");
  return dir ? dir : std::filesystem::current_path().string();
}

}  // namespace blocksim::study_test
