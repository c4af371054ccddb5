#pragma once
// The settings of one simulation run, as plain data: chosen by name from a diagram's
// <simulation> element or from C++.

#include <string>
#include <vector>

namespace blocksim {

struct SimulatorConfig {
  // "euler", "rk4" (fixed step), "dopri5", "cash_karp54" (adaptive), "rosenbrock4" (stiff).
  std::string solver = "rk4";
  double start = 0;
  double stop = 10;
  double step = 1e-4;   // fixed solvers: the step; adaptive solvers: the first trial step
  double rtol = 1e-6;   // adaptive solvers
  double atol = 1e-8;   // adaptive solvers
  double max_step = 0;  // adaptive solvers; 0: (stop - start) / 50, as Simulink's 'auto'; inf: none
  double output_step = 0;          // log on this grid; 0 logs every major step
  double event_tolerance = 1e-10;  // zero crossings are located to this width in time [s]
};

// The solver names SimulatorConfig accepts, for messages and listings.
const std::vector<std::string>& SolverNames();
bool IsFixedStep(const std::string& solver);

// One signal to record: a port reference ("motor.y"), an element of it or all (-1), and the
// column name in the log.
struct LogRequest {
  std::string port;
  int element = -1;
  std::string name;
};

}  // namespace blocksim
