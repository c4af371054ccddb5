#pragma once
// Runs one of the paper's diagrams (diagrams/paper/<name>.xml, or diagrams/<folder>/<name>.xml
// when the name is "<folder>/<name>") and keeps what the paper's tests read: the log, and the
// final value of every performance index.

#include <map>
#include <string>
#include <vector>

#include "core/loader/loaded_diagram.h"
#include "core/signal_log.h"

namespace blocksim::testing {

struct PaperRun {
  SignalLog log{{}};
  std::map<std::string, double> indices;  // block full name -> final value

  const std::vector<double>& times() const { return log.times(); }
  std::vector<double> Signal(const std::string& name) const;
  // Extremes of a signal over [from, to].
  double Min(const std::string& name, double from = 0, double to = 1e300) const;
  double Max(const std::string& name, double from = 0, double to = 1e300) const;
  // The root-mean-square deviation of a signal from `reference` over [from, to].
  double RmsDeviation(const std::string& name, double reference, double from, double to) const;
};

// Each diagram runs once per test binary; later calls return the same run.
const PaperRun& RunPaperDiagram(const std::string& name);

// A fresh run of the diagram with its <simulation> settings replaced (as --solver, --step, ...).
PaperRun RunPaperDiagramWith(const std::string& name, const SimulationOverrides& overrides);

}  // namespace blocksim::testing
