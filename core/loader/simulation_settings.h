#pragma once
// Turns a <simulation> element's settings into a SimulatorConfig. Times and tolerances are
// expressions over the diagram's parameters (stop="T_end"); the solver is one of SolverNames().

#include "core/loader/diagram_spec.h"
#include "core/loader/expression.h"
#include "core/simulator_config.h"

namespace blocksim {

// Throws Error at the element for an unknown solver (listing the known ones), a value that
// does not evaluate, and a value out of range (stop <= start, a step or tolerance <= 0).
SimulatorConfig ReadSimulation(const SimulationSpec& spec, const Scope& scope);

}  // namespace blocksim
