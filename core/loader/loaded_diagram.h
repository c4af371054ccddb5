#pragma once
// A diagram file as the loader hands it on: the built Diagram (blocks and connections, models
// instantiated, parameter expressions evaluated), the simulation settings, the signals to log and
// the figures to draw. Nothing here refers to XML; every element keeps its Origin
// ("file:line:column") so later errors can point back at the text.

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/diagram.h"
#include "core/base/errors.h"
#include "core/parameters.h"
#include "core/simulator_config.h"

namespace blocksim {

struct FigureLineSpec {
  std::string signal;  // a logged signal's name (its `as`), or a CSV column
  std::string label;
  std::string color;   // "#1f77b4", a tab10 name ("tab:orange"), or empty for the palette
  double width = 2.0;  // pixels
  std::string dash;    // "solid", "dashed", "dotted", "dashdot"
  Origin origin;
};

// A rectangle of data drawn enlarged in a corner of its axes.
struct FigureInsetSpec {
  std::pair<double, double> xlim;
  std::pair<double, double> ylim;
  std::string corner;  // "best", "upper right", "lower right", "upper left", "lower left"
  Origin origin;
};

struct FigureAxesSpec {
  int row = 0;
  int col = 0;
  int row_span = 1;
  int col_span = 1;
  std::string title;
  std::string xlabel;
  std::string ylabel;
  std::optional<std::pair<double, double>> xlim;
  std::optional<std::pair<double, double>> ylim;
  std::string legend;  // "best" (default), "none", or a corner as for insets
  std::vector<FigureLineSpec> lines;
  std::vector<FigureInsetSpec> insets;
  Origin origin;
};

struct FigureSpec {
  std::string file;  // relative to the run's output directory
  int width = 1600;
  int height = 1200;
  int rows = 1;
  int cols = 1;
  std::string title;
  std::vector<FigureAxesSpec> axes;
  Origin origin;
};

// A top-level <parameter> after evaluation (and after any --set override).
struct DiagramParameter {
  std::string name;
  double value = 0;
  std::string expression;  // the text that was evaluated: the file's value or the override
  std::string unit;
  Origin origin;
};

// One leaf block as it was instantiated: what a listing or a report needs without reaching into
// the Block object (which keeps its parameters in its own form).
struct BlockInstance {
  std::string full_name;  // "ctrl/eso"
  std::string type;       // "Nleso"
  Parameters parameters;  // as given to the registry, completed with the type's defaults
  Origin origin;
};

struct LoadedDiagram {
  std::string name;
  std::string path;
  Diagram diagram;
  SimulatorConfig config;
  std::vector<LogRequest> logs;
  std::vector<Origin> log_origins;  // log_origins[i] is where logs[i] was written
  std::vector<FigureSpec> figures;
  std::vector<DiagramParameter> parameters;
  std::vector<BlockInstance> blocks;  // every leaf, depth first in file order
  // The run's seed (<simulation seed>, or --seed). A block type with a `seed` parameter that a
  // diagram leaves unset gets a seed mixed from this and the block's full name, so two noise
  // sources in one diagram draw independent sequences and a run is repeatable.
  std::uint64_t seed = 1;
};

struct LoadOptions {
  // --set name=value: replaces the diagram parameter `name` before any expression is evaluated;
  // the value is itself an expression.
  std::vector<std::pair<std::string, std::string>> overrides;
  std::optional<std::uint64_t> seed;  // --seed
};

}  // namespace blocksim
