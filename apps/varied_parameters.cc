#include "apps/varied_parameters.h"

#include <string>
#include <utility>
#include <vector>

#include "apps/study_run_overrides.h"
#include "core/loader/diagram_loader.h"
#include "core/study/study_runs.h"

namespace blocksim {
namespace {

// Every place of the study that names a parameter, in the order of the file.
std::vector<StudyPlace> ParameterPlaces(const StudyDefinition& study) {
  std::vector<StudyPlace> places;
  for (int grid = 0; grid < static_cast<int>(study.grids.size()); ++grid) {
    const int count = static_cast<int>(study.grids[grid].parameters.size());
    for (int j = 0; j < count; ++j) places.push_back({StudySection::kGrid, grid, j});
  }
  if (study.samples) {
    const int count = static_cast<int>(study.samples->parameters.size());
    for (int j = 0; j < count; ++j) places.push_back({StudySection::kSamples, 0, j});
  }
  if (study.seeds) {
    const int count = static_cast<int>(study.seeds->parameters.size());
    for (int j = 0; j < count; ++j) places.push_back({StudySection::kSeeds, 0, j});
  }
  return places;
}

}  // namespace

void CheckVariedParameters(const StudySpec& spec, const DiagramSource& source,
                           const BlockRegistry& registry) {
  const StudyDefinition& study = spec.definition;
  const std::vector<std::pair<std::string, std::string>> first_run =
      StudyRunOverrides(StudyRun(study, 0));
  for (const StudyPlace& place : ParameterPlaces(study)) {
    const std::string& name = ParameterName(study, place);
    LoadOptions options;
    for (const auto& override : first_run) {
      if (override.first == name) options.overrides.push_back(override);
    }
    try {
      LoadDiagram(source, registry, options);
    } catch (const Error& error) {
      throw Error(spec.OriginOf(place), "parameter '" + name + "' (" +
                                            options.overrides.front().second +
                                            " in the first run): " + error.what());
    }
  }
}

}  // namespace blocksim
