#include "core/loader/study_spec.h"

namespace blocksim {

const Origin& StudySpec::OriginOf(const StudyPlace& place) const {
  switch (place.section) {
    case StudySection::kStudy:
      return origin;
    case StudySection::kGrid:
      return place.parameter < 0 ? grids[place.grid] : grid_parameters[place.grid][place.parameter];
    case StudySection::kSamples:
      return place.parameter < 0 ? samples : sample_parameters[place.parameter];
    case StudySection::kSeeds:
      return place.parameter < 0 ? seeds : seed_parameters[place.parameter];
    case StudySection::kKeep:
      break;
  }
  return keep;
}

}  // namespace blocksim
