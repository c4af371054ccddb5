#pragma once
// Helpers for the study-file tests: a scratch directory holding d.xml (a diagram file for
// studies to name), and a check that parsing a study fails at an exact origin with a message
// naming what it must.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/loader/study_spec.h"
#include "tests/support/scratch_dir.h"
#include "tests/support/source_tree.h"

namespace blocksim::study_test {

class StudyFiles {
 public:
  StudyFiles();
  std::string dir() const { return scratch_.path(); }
  // Writes `text` to dir/relative (creating folders) and returns that path.
  std::string Write(const std::string& relative, const std::string& text) const {
    return scratch_.Write(relative, text);
  }
  // Writes `text` as s.xml and parses it.
  StudySpec Parse(const std::string& text) const;
  // Passes when parsing `text` as s.xml throws a blocksim::Error at s.xml:`line_column` whose
  // message contains every fragment.
  testing::AssertionResult FailsAt(const std::string& text, const std::string& line_column,
                                   const std::vector<std::string>& fragments) const;

 private:
  test_support::ScratchDir scratch_;
};

}  // namespace blocksim::study_test
