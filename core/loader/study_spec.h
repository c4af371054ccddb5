#pragma once
// A study file as the parser hands it on: the StudyDefinition, with the diagram's path resolved
// against the study's folder, and the origin ("file:line:column") of every part, so that a
// runner can report what it finds later (a name the diagram does not define, a signal it does
// not log) at the element that wrote it.

#include <string>
#include <vector>

#include "core/base/errors.h"
#include "core/study/study_definition.h"

namespace blocksim {

struct StudySpec {
  std::string path;  // the study file
  StudyDefinition definition;
  Origin origin;                                     // <study>
  std::vector<Origin> grids;                         // the i-th <grid>
  std::vector<std::vector<Origin>> grid_parameters;  // its j-th <parameter>
  Origin samples;
  std::vector<Origin> sample_parameters;
  Origin seeds;
  std::vector<Origin> seed_parameters;
  Origin keep;  // empty without <keep>

  const Origin& OriginOf(const StudyPlace& place) const;
};

}  // namespace blocksim
