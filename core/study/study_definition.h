#pragma once
// A study: one diagram run many times, with what varies from run to run. A plain struct that
// the study-file parser fills (docs/study-format.md) and that C++ code may build directly;
// study_runs.h turns it into runs.
//
// A study varies named parameters: a diagram parameter ("omega0") or a block or model
// parameter through the instance path ("nleso.omega0", "nleso/eso.w0"). Resolving the names
// against the diagram is the runner's job; here they are only checked for their form.
//
// The runs are the grid points crossed with the samples crossed with the seed replicates:
//   runs = G * S * R,   k = (g * S + s) * R + r
// G the product of the grids' sizes (1 without grids), S the sample count (1 without samples),
// R the replicate count (1 without seeds).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/study/distribution.h"
#include "core/study/study_problem.h"

namespace blocksim {

// More runs than this is refused: at even 0.1 s a run it is more than a day of one core, and a
// count past it is far likelier a slip (a crossed grid meant to be zipped, a digit too many).
inline constexpr int kMaxRuns = 1'000'000;

struct GridParameter {
  std::string name;
  std::vector<double> values;
};

enum class GridCombine {
  kCross,  // every combination; the last parameter varies fastest
  kZip,    // the i-th values of all parameters together; equal lengths
};

struct Grid {
  GridCombine combine = GridCombine::kCross;
  std::vector<GridParameter> parameters;
};

struct SampledParameter {
  std::string name;
  Distribution distribution;
};

enum class SampleMethod { kRandom, kLatinHypercube };

struct Samples {
  int count = 1;
  SampleMethod method = SampleMethod::kRandom;
  std::vector<SampledParameter> parameters;
};

// `count` replicates of every grid point and sample, each with its own seeds.
struct Seeds {
  int count = 1;
  // Seed parameters, each given its own seed; none: the run seed (<simulation seed>) varies.
  std::vector<std::string> parameters;
};

// What a run keeps besides its index, its values and the diagram's indices.
struct Keep {
  std::vector<std::string> signals;  // logged signals (their 'as' names)
  int decimate = 1;                  // every decimate-th sample of them, from the first
};

struct StudyDefinition {
  std::string name;
  std::string diagram;  // the diagram file
  std::uint64_t seed = 1;
  std::vector<Grid> grids;  // crossed with each other, the first outermost
  std::optional<Samples> samples;
  std::optional<Seeds> seeds;
  Keep keep;
};

// The number of points of a grid: the product of its parameters' value counts (cross) or the
// first one's count (zip). It saturates at kMaxRuns + 1, past which a study is refused anyway,
// so that no product overflows.
std::int64_t GridSize(const Grid& grid);

// The first problem of the definition, in the order of the study file (its sections, then
// their parameters), then the study as a whole: a name given twice, nothing varied, more than
// kMaxRuns runs.
std::optional<StudyProblem> FindStudyProblem(const StudyDefinition& study);

// The name of the parameter at `place` (a place with parameter >= 0).
const std::string& ParameterName(const StudyDefinition& study, const StudyPlace& place);

// Throws blocksim::Error (without origin) naming the problem's place in words.
void CheckStudy(const StudyDefinition& study);

}  // namespace blocksim
