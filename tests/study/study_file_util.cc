#include "tests/study/study_file_util.h"

#include "core/loader/study_parser.h"
#include "core/loader/xml_source.h"
#include "tests/support/error_expectations.h"

namespace blocksim::study_test {

StudyFiles::StudyFiles() { Write("d.xml", "<diagram/>"); }

StudySpec StudyFiles::Parse(const std::string& text) const {
  return ParseStudy(XmlSource::Read(Write("s.xml", text)));
}

testing::AssertionResult StudyFiles::FailsAt(const std::string& text,
                                             const std::string& line_column,
                                             const std::vector<std::string>& fragments) const {
  return test_support::FailsAt([&] { Parse(text); }, dir() + "/s.xml:" + line_column, fragments);
}

}  // namespace blocksim::study_test
