#pragma once
// x' = -x, x(0) = 1, whose solution x(t) = exp(-t) the solver tests compare against.

#include "tests/core/diagram_runner.h"

namespace blocksim::testing {

inline Diagram Decay() {
  Diagram d("decay");
  AddBlock(d, "x", "Integrator", {{"x0", 1.0}});
  AddBlock(d, "minus", "Gain", {{"k", -1.0}});
  d.Connect("x.y", "minus.u");
  d.Connect("minus.y", "x.u");
  return d;
}

}  // namespace blocksim::testing
