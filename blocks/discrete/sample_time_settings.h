#pragma once
// The sample time of a sampled block, and the two fields its parameter table ends with: the
// block's discrete state changes at the hits t_k = offset + k * period (core/port.h SampleTime).

#include <vector>

#include "core/parameter_table.h"
#include "core/port.h"

namespace blocksim {

struct SampleTimeSettings {
  double period = 0.1;  // [s]
  double offset = 0;    // [s]

  SampleTime sample_time() const { return {period, offset}; }
};

// `fields` followed by "period" and "offset", for a settings struct derived from
// SampleTimeSettings.
template <class Settings>
std::vector<ParameterField<Settings>> WithSampleTime(std::vector<ParameterField<Settings>> fields) {
  fields.push_back(
      Field<Settings>("period", &SampleTimeSettings::period, "s", "the time between samples")
          .Rule(Positive()));
  fields.push_back(
      Field<Settings>("offset", &SampleTimeSettings::offset, "s", "the time of the first sample")
          .Rule(NonNegative()));
  return fields;
}

}  // namespace blocksim
