#include "tests/paper/paper_run.h"

#include <cmath>
#include <limits>

#include "blocks/standard_blocks.h"
#include "core/loader/diagram_loader.h"
#include "core/simulator.h"
#include "tests/support/source_tree.h"

namespace blocksim::testing {
namespace {

// diagrams/paper/<name>.xml, or diagrams/<name>.xml for a name with its folder.
std::string DiagramPath(const std::string& name) {
  const std::string folder = name.find('/') == std::string::npos ? "paper/" : "";
  return test_support::SourceDir() + "/diagrams/" + folder + name + ".xml";
}

PaperRun Run(const std::string& name, const SimulationOverrides& overrides = {}) {
  LoadOptions options;
  options.simulation = overrides;
  LoadedFile file = LoadDiagram(DiagramPath(name), StandardBlocks(), options);
  CompiledModel model = CompileLoaded(std::move(file.diagram), file.loaded);
  Simulator simulator(model, file.loaded.config, file.loaded.logs);
  simulator.Run();
  PaperRun run;
  run.log = simulator.log();
  for (const CompiledModel::NamedIndex& index : model.PerformanceIndices()) {
    run.indices[index.name] = simulator.SignalValue(index.slot);
  }
  return run;
}

}  // namespace

std::vector<double> PaperRun::Signal(const std::string& name) const {
  const int column = log.FindColumn(name);
  if (column < 0) throw std::invalid_argument("no logged signal '" + name + "'");
  return log.Column(column);
}

double PaperRun::Min(const std::string& name, double from, double to) const {
  const std::vector<double> values = Signal(name);
  double lowest = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < values.size(); ++i) {
    if (times()[i] >= from && times()[i] <= to) lowest = std::min(lowest, values[i]);
  }
  return lowest;
}

double PaperRun::Max(const std::string& name, double from, double to) const {
  const std::vector<double> values = Signal(name);
  double highest = -std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < values.size(); ++i) {
    if (times()[i] >= from && times()[i] <= to) highest = std::max(highest, values[i]);
  }
  return highest;
}

double PaperRun::RmsDeviation(const std::string& name, double reference, double from,
                              double to) const {
  const std::vector<double> values = Signal(name);
  double sum = 0;
  int count = 0;
  for (size_t i = 0; i < values.size(); ++i) {
    if (times()[i] < from || times()[i] > to) continue;
    sum += (values[i] - reference) * (values[i] - reference);
    ++count;
  }
  return std::sqrt(sum / count);
}

const PaperRun& RunPaperDiagram(const std::string& name) {
  static std::map<std::string, PaperRun> runs;
  auto it = runs.find(name);
  if (it == runs.end()) it = runs.emplace(name, Run(name)).first;
  return it->second;
}

PaperRun RunPaperDiagramWith(const std::string& name, const SimulationOverrides& overrides) {
  return Run(name, overrides);
}

}  // namespace blocksim::testing
