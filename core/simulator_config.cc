#include "core/simulator_config.h"

namespace blocksim {

const std::vector<std::string>& SolverNames() {
  static const std::vector<std::string> names = {"euler", "rk4", "dopri5", "cash_karp54",
                                                 "rosenbrock4"};
  return names;
}

bool IsFixedStep(const std::string& solver) { return solver == "euler" || solver == "rk4"; }

}  // namespace blocksim
