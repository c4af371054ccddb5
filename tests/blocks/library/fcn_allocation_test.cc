// A run of the Lorenz system through one Fcn allocates nothing: the expression is compiled into
// the run's workspace when the simulator is built, and each evaluation only copies the inputs
// in. Its own binary, because it replaces the global operator new.

#include <gtest/gtest.h>

#include "blocks/math/fcn.h"
#include "blocks/math/integrator.h"
#include "tests/core/allocation_counter.h"
#include "tests/core/diagram_runner.h"

namespace blocksim {
namespace {

TEST(FcnAllocation, NoneDuringARun) {
  Diagram d("lorenz");
  d.Add<Fcn>("f", FcnSettings{.expression = "s*(x_2 - x_1), x_1*(r - x_3) - x_2, x_1*x_2 - b*x_3",
                              .inputs = "x",
                              .widths = {3},
                              .constants = "s r b",
                              .values = {10, 28, 8.0 / 3}});
  d.Add<Integrator>("x", IntegratorSettings{.x0 = {1, 1, 1}, .width = 3});
  d.Connect("f.y", "x.u");
  d.Connect("x.y", "f.x");
  CompiledModel model = CompiledModel::Compile(std::move(d));
  for (const char* solver : {"rk4", "dopri5"}) {
    SimulatorConfig config;
    config.solver = solver;
    config.stop = 2;
    config.step = 1e-3;
    config.output_step = 1e-2;
    Simulator simulator(model, config, {{"x.y", -1, "x"}});
    const long before = testing::AllocationCount();
    const RunStats stats = simulator.Run();
    EXPECT_EQ(testing::AllocationCount() - before, 0) << solver;
    EXPECT_GT(stats.derivative_evaluations, 100) << solver;  // the run did run
  }
}

}  // namespace
}  // namespace blocksim
