#pragma once
// The columns of a run's signal log traced back to the <signal> elements that asked for them,
// with the unit of the port each records: for metrics.json's units, for signals.csv's header
// with --csv-units, and to find two <signal>s whose columns would share a name.

#include <string>
#include <vector>

#include "core/compiled_model.h"
#include "core/loader/loaded_diagram.h"
#include "core/signal_log.h"

namespace blocksim {

struct LoggedColumn {
  std::string name;  // as in the log: "x", or "x[0]" for an element of a vector signal
  std::string unit;  // the port's unit; empty when it declares none
  size_t log = 0;    // the index of its <signal> in LoadedDiagram::logs
};

// One entry per column of `log`, which a simulator built from `loaded.logs` over `model`.
std::vector<LoggedColumn> LoggedColumns(const LoadedDiagram& loaded, const CompiledModel& model,
                                        const SignalLog& log);

// Throws Error at the later <signal> when two columns have one name, e.g. as="x[0]" beside a
// vector signal logged as x (whose columns are x[0], x[1], ...).
void CheckDistinctColumns(const std::vector<LoggedColumn>& columns, const LoadedDiagram& loaded);

// signals.csv's header with units, "time [s]" then "y [rad/s]"; a column without a unit keeps
// its bare name.
std::vector<std::string> HeaderWithUnits(const std::vector<LoggedColumn>& columns);

}  // namespace blocksim
