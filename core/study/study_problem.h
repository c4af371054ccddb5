#pragma once
// What is wrong with a study definition and where: a place named in the terms of the study
// file (the <samples> section, its second parameter), the field (attribute) at fault, and a
// message. The parser turns the place into a file:line:column; a study built in C++ gets it in
// words.

#include <optional>
#include <string>
#include <string_view>

namespace blocksim {

enum class StudySection { kStudy, kGrid, kSamples, kSeeds, kKeep };

// "study", "grid", "samples", "seeds", "keep": the element of the study file.
std::string_view SectionName(StudySection section);

struct StudyPlace {
  StudySection section = StudySection::kStudy;
  int grid = 0;        // which grid, for kGrid
  int parameter = -1;  // which parameter of the section, or -1 for the section itself
};

// A problem of one field: the field ("normal", "truncate") and a predicate ("needs a positive
// standard deviation, got -0.02") to follow the field's description.
struct FieldProblem {
  std::string field;
  std::string message;
};

struct StudyProblem {
  StudyPlace place;
  FieldProblem problem;               // an empty field: the place as a whole
  std::optional<StudyPlace> earlier;  // for a name given twice: where it came first
};

}  // namespace blocksim
