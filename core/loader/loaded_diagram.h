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

#include "core/base/errors.h"
#include "core/diagram.h"
#include "core/loader/figure_spec.h"
#include "core/parameters.h"
#include "core/run_limits.h"
#include "core/simulator_config.h"

namespace blocksim {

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

// A seed parameter that the diagram sets (so the run seed does not derive it), and the --set name
// that changes it: a diagram parameter when the value passes unchanged from one down to the
// block, as Fig. 5's noise_seed reaches both drives' noise blocks, else the parameter itself.
struct DiagramSetSeed {
  std::string parameter;  // "leso_drive/noise.seed"
  std::string set_name;   // "noise_seed", or "leso_drive/noise.seed"
};

// Everything a diagram file says besides its blocks and wiring; it stays with the run while the
// Diagram itself is compiled (LoadedFile below).
struct LoadedDiagram {
  std::string name;
  std::string path;
  std::uint64_t content_hash = 0;  // of the diagram file's bytes as loaded (DiagramSpec)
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
  std::vector<DiagramSetSeed> set_seeds;  // in the order of `blocks`
};

// What LoadDiagram returns: the built diagram, which compilation consumes, and the rest.
struct LoadedFile {
  Diagram diagram;
  LoadedDiagram loaded;
};

// Settings that replace the diagram's <simulation> ones (--solver, --stop, --step, --rtol,
// --atol).
struct SimulationOverrides {
  std::optional<std::string> solver = {};
  std::optional<double> stop = {};
  std::optional<double> step = {};
  std::optional<double> rtol = {};
  std::optional<double> atol = {};
};

// Everything a user may replace in a diagram when loading it; applied inside the loader, so that
// a run with overrides is exactly the run of the edited file.
struct LoadOptions {
  // --set name=value, the value an expression, the last of a name winning:
  //   "omega0"         the diagram parameter omega0, before any expression is evaluated;
  //   "nleso.omega0"   parameter omega0 of the model instance nleso;
  //   "nleso/eso.w0"   parameter w0 of the block nleso/eso.
  // An instance's value is evaluated in the scope of the file that names the instance, as the
  // attribute it replaces. An override that names nothing is an error that says what exists.
  std::vector<std::pair<std::string, std::string>> overrides;
  std::optional<std::uint64_t> seed;  // --seed
  SimulationOverrides simulation;
  RunLimits limits;  // --max-steps, --max-log-rows
};

}  // namespace blocksim
