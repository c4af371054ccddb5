#include "apps/sweep_figures.h"

#include <cctype>
#include <filesystem>
#include <set>

#include "apps/name_groups.h"
#include "apps/sweep_plots.h"
#include "core/study/study_runs.h"
#include "renderer/render.h"

namespace blocksim {
namespace {

std::string FileStem(std::string name) {
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-' && c != '_') c = '_';
  }
  return name;
}

class FigureList {
 public:
  // <group>_<suffix>, made unique.
  void Add(const NameGroup& group, const std::string& suffix, renderer::Figure figure) {
    const std::string stem = FileStem(group.Words("_"));
    std::string file = stem + suffix;
    for (int n = 2; !files_.insert(file).second; ++n) {
      file = stem + "_" + std::to_string(n) + suffix;
    }
    figures_.push_back({file, std::move(figure)});
  }
  std::vector<SweepFigure> Take() { return std::move(figures_); }

 private:
  std::set<std::string> files_;
  std::vector<SweepFigure> figures_;
};

}  // namespace

std::vector<SweepFigure> SweepFigures(const StudyDefinition& study,
                                      const std::vector<RunRecord>& runs) {
  std::vector<const RunRecord*> finished;
  for (const RunRecord& run : runs) {
    if (run.ok()) finished.push_back(&run);
  }
  if (finished.empty()) return {};
  std::string title = study.name + ": " + std::to_string(finished.size()) + " runs";
  if (finished.size() < runs.size()) {
    title = study.name + ": " + std::to_string(finished.size()) + " of " +
            std::to_string(runs.size()) + " runs (" +
            std::to_string(runs.size() - finished.size()) + " failed, left out)";
  }
  std::vector<std::string> index_names;
  for (const auto& [name, value] : finished.front()->indices) index_names.push_back(name);
  const std::vector<NameGroup> index_groups = GroupNames(index_names);
  FigureList figures;

  std::vector<const GridParameter*> grid_parameters;
  for (const Grid& grid : study.grids) {
    for (const GridParameter& parameter : grid.parameters) grid_parameters.push_back(&parameter);
  }
  if (grid_parameters.size() == 1 && grid_parameters[0]->values.size() > 1) {
    const GridParameter& parameter = *grid_parameters[0];
    for (const NameGroup& group : index_groups) {
      figures.Add(group, "_vs_" + FileStem(parameter.name) + ".png",
                  IndexSweepFigure(group, parameter, finished, title));
    }
  }

  const StudyShape shape = Shape(study);
  if (shape.samples * shape.replicates > 1 && shape.grid_points <= kMaxHistogramPoints) {
    std::vector<GridPointRuns> points(static_cast<size_t>(shape.grid_points));
    for (const RunRecord* run : finished) {
      GridPointRuns& point = points[static_cast<size_t>(run->point.grid_point)];
      if (shape.grid_points > 1 && point.label.empty()) {
        point.label = GridPointLabel(study, run->point);
      }
      point.runs.push_back(run);
    }
    std::erase_if(points, [](const GridPointRuns& point) { return point.runs.empty(); });
    for (const NameGroup& group : index_groups) {
      figures.Add(group, "_histogram.png", IndexHistogramFigure(group, points, title));
    }
  }

  for (const NameGroup& group : GroupNames(study.keep.signals)) {
    figures.Add(group, "_envelope.png", EnvelopeFigure(group, finished, title));
  }
  return figures.Take();
}

void WriteSweepFigures(const StudyDefinition& study, const std::vector<RunRecord>& runs,
                       const std::string& directory) {
  const std::filesystem::path folder = std::filesystem::path(directory) / "figures";
  std::filesystem::create_directories(folder);
  std::set<std::filesystem::path> written;
  for (const SweepFigure& figure : SweepFigures(study, runs)) {
    renderer::RenderPng(figure.figure, (folder / figure.file).string());
    written.insert(folder / figure.file);
  }
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    if (entry.path().extension() == ".png" && !written.contains(entry.path())) {
      std::filesystem::remove(entry.path());
    }
  }
}

}  // namespace blocksim
