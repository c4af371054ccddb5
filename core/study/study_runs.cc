#include "core/study/study_runs.h"

#include <algorithm>

#include "core/base/errors.h"
#include "core/base/hash64.h"
#include "core/study/counter_random.h"

namespace blocksim {
namespace {

constexpr std::uint64_t kSeedCount = std::uint64_t{1} << 53;
constexpr double kBelowOne = 1 - 0x1p-53;  // the largest double below 1

// The digits of `value` in the mixed radix `sizes`, the last digit fastest.
std::vector<int> MixedRadix(int value, const std::vector<int>& sizes) {
  std::vector<int> digits(sizes.size());
  for (int i = static_cast<int>(sizes.size()) - 1; i >= 0; --i) {
    digits[i] = value % sizes[i];
    value /= sizes[i];
  }
  return digits;
}

void AddGridValues(const StudyDefinition& study, int grid_point, RunPoint& run) {
  std::vector<int> grid_sizes;
  for (const Grid& grid : study.grids) grid_sizes.push_back(static_cast<int>(GridSize(grid)));
  const std::vector<int> points = MixedRadix(grid_point, grid_sizes);
  for (std::size_t g = 0; g < study.grids.size(); ++g) {
    const std::vector<GridParameter>& parameters = study.grids[g].parameters;
    std::vector<int> indices(parameters.size(), points[g]);
    if (study.grids[g].combine == GridCombine::kCross) {
      std::vector<int> sizes;
      for (const GridParameter& parameter : parameters) {
        sizes.push_back(static_cast<int>(parameter.values.size()));
      }
      indices = MixedRadix(points[g], sizes);
    }
    for (std::size_t j = 0; j < parameters.size(); ++j) {
      run.values.emplace_back(parameters[j].name, parameters[j].values[indices[j]]);
    }
  }
}

double SampleUnit(const StudyDefinition& study, const std::string& name, int sample) {
  const double u = UnitInterval(SplitMix64Word(StreamKey(study.seed, "value", name), sample));
  const Samples& samples = *study.samples;
  if (samples.method == SampleMethod::kRandom) return u;
  const std::uint64_t stratum =
      PermuteIndex(StreamKey(study.seed, "stratum", name), samples.count, sample);
  // The sum may round up to the next stratum's edge; only 1 itself must be avoided.
  return std::min((static_cast<double>(stratum) + u) / samples.count, kBelowOne);
}

// `index` = s R + r numbers the (sample, replicate) pairs, which all get distinct seeds.
std::uint64_t ReplicateSeed(const StudyDefinition& study, const std::string& name,
                            std::uint64_t index) {
  return PermuteIndex(StreamKey(study.seed, "seed", name), kSeedCount, index);
}

}  // namespace

StudyShape Shape(const StudyDefinition& study) {
  CheckStudy(study);
  StudyShape shape;
  for (const Grid& grid : study.grids) shape.grid_points *= static_cast<int>(GridSize(grid));
  if (study.samples) shape.samples = study.samples->count;
  if (study.seeds) shape.replicates = study.seeds->count;
  return shape;
}

int RunCount(const StudyDefinition& study) { return Shape(study).runs(); }

RunPoint StudyRun(const StudyDefinition& study, int k) {
  const StudyShape shape = Shape(study);
  if (k < 0 || k >= shape.runs()) {
    throw Error({}, "study '" + study.name + "' has no run " + std::to_string(k) +
                        ": its runs are 0 to " + std::to_string(shape.runs() - 1));
  }
  RunPoint run;
  run.index = k;
  run.replicate = k % shape.replicates;
  run.sample = k / shape.replicates % shape.samples;
  run.grid_point = k / shape.replicates / shape.samples;
  AddGridValues(study, run.grid_point, run);
  if (study.samples) {
    for (const SampledParameter& parameter : study.samples->parameters) {
      run.values.emplace_back(
          parameter.name,
          Quantile(parameter.distribution, SampleUnit(study, parameter.name, run.sample)));
    }
  }
  if (study.seeds) {
    const std::uint64_t index =
        static_cast<std::uint64_t>(run.sample) * shape.replicates + run.replicate;
    for (const std::string& name : study.seeds->parameters) {
      run.seeds.emplace_back(name, ReplicateSeed(study, name, index));
    }
    if (study.seeds->parameters.empty()) run.run_seed = ReplicateSeed(study, "", index);
  }
  return run;
}

}  // namespace blocksim
