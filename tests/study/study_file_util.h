#pragma once
// Helpers for the study-file tests: a fresh directory per test to write studies (and the
// diagram they name) into, and a check that parsing fails at an exact origin with a message
// naming what it must.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/loader/study_spec.h"

namespace blocksim::study_test {

class StudyFiles {
 public:
  // Empties and creates a directory named after the running test, holding d.xml (a diagram
  // file for studies to name).
  StudyFiles();
  const std::string& dir() const { return dir_; }
  // Writes `text` to dir/relative (creating folders) and returns that path.
  std::string Write(const std::string& relative, const std::string& text) const;
  // Writes `text` as s.xml and parses it.
  StudySpec Parse(const std::string& text) const;
  // Passes when parsing `text` as s.xml throws a blocksim::Error at s.xml:`line_column` whose
  // message contains every fragment.
  testing::AssertionResult FailsAt(const std::string& text, const std::string& line_column,
                                   const std::vector<std::string>& fragments) const;

 private:
  std::string dir_;
};

// The source tree (BLOCKSIM_SOURCE_DIR, or the working directory, which ctest sets to it).
std::string SourceDir();

}  // namespace blocksim::study_test
