#include "core/study/study_definition.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string_view>

#include "core/base/errors.h"

namespace blocksim {
namespace {

// Counts saturate at kMaxRuns + 1, so that a product of two never overflows.
std::int64_t Saturated(std::int64_t n) { return std::min<std::int64_t>(n, kMaxRuns + 1); }
std::int64_t SaturatedProduct(std::int64_t a, std::int64_t b) {
  return Saturated(Saturated(a) * Saturated(b));
}

bool IsIdentifier(std::string_view text) {
  const auto name_char = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  };
  return !text.empty() && !std::isdigit(static_cast<unsigned char>(text[0])) &&
         std::all_of(text.begin(), text.end(), name_char);
}

// A block's name: non-empty, without '.', '/' or blanks (see core/diagram.cc).
bool IsBlockName(std::string_view text) {
  return !text.empty() && text.find_first_of("./ \t\r\n") == std::string_view::npos;
}

// "omega0", or "nleso.omega0" and "nleso/eso.w0": an instance path, '.', a parameter.
bool IsVariedName(std::string_view name) {
  const std::size_t dot = name.rfind('.');
  if (dot == std::string_view::npos) return IsIdentifier(name);
  std::string_view path = name.substr(0, dot);
  for (std::size_t slash; (slash = path.find('/')) != std::string_view::npos;) {
    if (!IsBlockName(path.substr(0, slash))) return false;
    path.remove_prefix(slash + 1);
  }
  return IsBlockName(path) && IsIdentifier(name.substr(dot + 1));
}

std::optional<FieldProblem> CheckName(const std::string& name) {
  if (IsVariedName(name)) return std::nullopt;
  return FieldProblem{"name",
                      "must name a diagram parameter ('omega0') or a block parameter through its "
                      "instance path ('nleso.omega0', 'nleso/eso.w0'), got '" +
                          name + "'"};
}

constexpr StudyPlace kStudyPlace{StudySection::kStudy, 0, -1};

StudyProblem Problem(StudyPlace place, FieldProblem problem) {
  return {place, std::move(problem), std::nullopt};
}
StudyProblem Problem(StudyPlace place, std::string field, std::string message) {
  return Problem(place, {std::move(field), std::move(message)});
}

struct NamedPlace {
  const std::string* name;
  StudyPlace place;
};

// Every name the study varies or seeds, in file order.
std::vector<NamedPlace> Names(const StudyDefinition& study) {
  std::vector<NamedPlace> names;
  for (int g = 0; g < static_cast<int>(study.grids.size()); ++g) {
    const std::vector<GridParameter>& parameters = study.grids[g].parameters;
    for (int j = 0; j < static_cast<int>(parameters.size()); ++j) {
      names.push_back({&parameters[j].name, {StudySection::kGrid, g, j}});
    }
  }
  if (study.samples) {
    for (int j = 0; j < static_cast<int>(study.samples->parameters.size()); ++j) {
      names.push_back({&study.samples->parameters[j].name, {StudySection::kSamples, 0, j}});
    }
  }
  if (study.seeds) {
    for (int j = 0; j < static_cast<int>(study.seeds->parameters.size()); ++j) {
      names.push_back({&study.seeds->parameters[j], {StudySection::kSeeds, 0, j}});
    }
  }
  return names;
}

std::optional<StudyProblem> CheckGrid(const Grid& grid, int g) {
  if (grid.parameters.empty()) {
    return Problem({StudySection::kGrid, g, -1}, "", "has no parameters");
  }
  for (int j = 0; j < static_cast<int>(grid.parameters.size()); ++j) {
    const GridParameter& parameter = grid.parameters[j];
    const StudyPlace place{StudySection::kGrid, g, j};
    if (auto problem = CheckName(parameter.name)) return Problem(place, *problem);
    if (parameter.values.empty()) return Problem(place, "values", "lists no values");
    if (!std::all_of(parameter.values.begin(), parameter.values.end(),
                     [](double v) { return std::isfinite(v); })) {
      return Problem(place, "values", "holds a value that is not finite");
    }
    const GridParameter& first = grid.parameters.front();
    if (grid.combine == GridCombine::kZip && parameter.values.size() != first.values.size()) {
      return Problem(place, "",
                     "has " + std::to_string(parameter.values.size()) + " values, but '" +
                         first.name + "', the first parameter of its zipped grid, has " +
                         std::to_string(first.values.size()) +
                         ": a zipped grid takes the i-th values of all its parameters together");
    }
  }
  return std::nullopt;
}

std::optional<StudyProblem> CheckSamples(const Samples& samples) {
  const StudyPlace place{StudySection::kSamples, 0, -1};
  if (samples.count < 1) {
    return Problem(place, "count", "must be at least 1, got " + std::to_string(samples.count));
  }
  if (samples.parameters.empty()) return Problem(place, "", "has no parameters");
  for (int j = 0; j < static_cast<int>(samples.parameters.size()); ++j) {
    const SampledParameter& parameter = samples.parameters[j];
    const StudyPlace at{StudySection::kSamples, 0, j};
    if (auto problem = CheckName(parameter.name)) return Problem(at, *problem);
    if (auto problem = CheckDistribution(parameter.distribution)) return Problem(at, *problem);
  }
  return std::nullopt;
}

std::optional<StudyProblem> CheckSeeds(const Seeds& seeds) {
  if (seeds.count < 1) {
    return Problem({StudySection::kSeeds, 0, -1}, "count",
                   "must be at least 1, got " + std::to_string(seeds.count));
  }
  for (int j = 0; j < static_cast<int>(seeds.parameters.size()); ++j) {
    if (auto problem = CheckName(seeds.parameters[j])) {
      return Problem({StudySection::kSeeds, 0, j}, *problem);
    }
  }
  return std::nullopt;
}

std::optional<StudyProblem> CheckKeep(const Keep& keep) {
  const StudyPlace place{StudySection::kKeep, 0, -1};
  for (auto signal = keep.signals.begin(); signal != keep.signals.end(); ++signal) {
    if (signal->empty()) return Problem(place, "signals", "names an empty signal");
    if (std::find(keep.signals.begin(), signal, *signal) != signal) {
      return Problem(place, "signals", "lists signal '" + *signal + "' twice");
    }
  }
  if (keep.decimate < 1) {
    return Problem(place, "decimate", "must be at least 1, got " + std::to_string(keep.decimate));
  }
  return std::nullopt;
}

std::optional<StudyProblem> CheckNamesOnce(const StudyDefinition& study) {
  const std::vector<NamedPlace> names = Names(study);
  for (auto later = names.begin(); later != names.end(); ++later) {
    for (auto earlier = names.begin(); earlier != later; ++earlier) {
      if (*earlier->name != *later->name) continue;
      const bool seeded = later->place.section == StudySection::kSeeds;
      const bool both_seeded = seeded && earlier->place.section == StudySection::kSeeds;
      const std::string what = both_seeded ? "is seeded twice"
                               : seeded    ? "is a seed parameter and also varied: it takes a "
                                             "new seed in every replicate, so it cannot also "
                                             "take grid or sampled values"
                                           : "is varied twice";
      return StudyProblem{later->place, {"", what}, earlier->place};
    }
  }
  return std::nullopt;
}

std::optional<StudyProblem> CheckRunCount(const StudyDefinition& study) {
  std::int64_t grid_points = 1;
  for (const Grid& grid : study.grids) grid_points = SaturatedProduct(grid_points, GridSize(grid));
  const std::int64_t samples = study.samples ? study.samples->count : 1;
  const std::int64_t replicates = study.seeds ? study.seeds->count : 1;
  const std::int64_t runs = SaturatedProduct(SaturatedProduct(grid_points, samples), replicates);
  if (runs <= kMaxRuns) return std::nullopt;
  const std::string limit = std::to_string(kMaxRuns);
  const auto count = [&](std::int64_t n, const std::string& what) {
    return (n > kMaxRuns ? "over " + limit : std::to_string(n)) + " " + what + (n == 1 ? "" : "s");
  };
  const bool exact = grid_points <= kMaxRuns && samples <= kMaxRuns && replicates <= kMaxRuns;
  return Problem(
      kStudyPlace, "",
      "has " + (exact ? std::to_string(grid_points * samples * replicates) : "over " + limit) +
          " runs (" + count(grid_points, "grid point") + " x " + count(samples, "sample") + " x " +
          count(replicates, "replicate") + "), more than the limit of " + limit);
}

std::string Describe(const StudyDefinition& study, const StudyPlace& place) {
  std::string words(SectionName(place.section));
  if (place.section == StudySection::kGrid) words += " " + std::to_string(place.grid + 1);
  if (place.parameter >= 0) words += " parameter '" + ParameterName(study, place) + "'";
  return words;
}

}  // namespace

std::string_view SectionName(StudySection section) {
  constexpr std::string_view kNames[] = {"study", "grid", "samples", "seeds", "keep"};
  return kNames[static_cast<int>(section)];
}

const std::string& ParameterName(const StudyDefinition& study, const StudyPlace& place) {
  switch (place.section) {
    case StudySection::kGrid:
      return study.grids[place.grid].parameters[place.parameter].name;
    case StudySection::kSamples:
      return study.samples->parameters[place.parameter].name;
    default:  // kSeeds: the only other section with parameters
      return study.seeds->parameters[place.parameter];
  }
}

std::int64_t GridSize(const Grid& grid) {
  if (grid.parameters.empty()) return 0;
  if (grid.combine == GridCombine::kZip) {
    return Saturated(static_cast<std::int64_t>(grid.parameters.front().values.size()));
  }
  std::int64_t size = 1;
  for (const GridParameter& parameter : grid.parameters) {
    size = SaturatedProduct(size, static_cast<std::int64_t>(parameter.values.size()));
  }
  return size;
}

std::optional<StudyProblem> FindStudyProblem(const StudyDefinition& study) {
  for (int g = 0; g < static_cast<int>(study.grids.size()); ++g) {
    if (auto problem = CheckGrid(study.grids[g], g)) return problem;
  }
  if (study.samples) {
    if (auto problem = CheckSamples(*study.samples)) return problem;
  }
  if (study.seeds) {
    if (auto problem = CheckSeeds(*study.seeds)) return problem;
  }
  if (auto problem = CheckKeep(study.keep)) return problem;
  if (auto problem = CheckNamesOnce(study)) return problem;
  if (study.grids.empty() && !study.samples && !study.seeds) {
    return Problem(kStudyPlace, "", "varies nothing: give it a <grid>, <samples> or <seeds>");
  }
  return CheckRunCount(study);
}

void CheckStudy(const StudyDefinition& study) {
  const std::optional<StudyProblem> problem = FindStudyProblem(study);
  if (!problem) return;
  std::string message = "study '" + study.name + "'";
  if (problem->place.section != StudySection::kStudy) {
    message += ", " + Describe(study, problem->place);
  }
  if (!problem->problem.field.empty()) message += " (" + problem->problem.field + ")";
  message += " " + problem->problem.message;
  if (problem->earlier) message += " (first as " + Describe(study, *problem->earlier) + ")";
  throw Error({}, message);
}

}  // namespace blocksim
