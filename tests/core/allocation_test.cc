// No heap allocation in the simulation loop: after setup, a whole run of an ADRC-sized loop with
// events, sample hits and an output grid allocates nothing.

#include <gtest/gtest.h>

#include <cmath>

#include "tests/core/allocation_counter.h"
#include "tests/core/diagram_runner.h"

namespace blocksim {
namespace {

using testing::AddBlock;

// A relay tracking a sine plus a step, through a saturation, with a sampled hold: time events,
// zero crossings, sample hits and the output grid all in one loop.
Diagram EverythingLoop() {
  Diagram d("loop");
  AddBlock(d, "sine", "Sine", {{"amplitude", 1.0}, {"frequency", 2 * M_PI}});
  AddBlock(d, "ref", "Step", {{"time", 0.3}, {"before", 0.0}, {"after", 0.2}});
  AddBlock(d, "error", "Sum", {{"signs", std::string("++-")}});
  AddBlock(d, "relay", "Sign");
  AddBlock(d, "limit", "Saturation", {{"lower", -0.5}, {"upper", 0.5}});
  AddBlock(d, "x", "Integrator");
  AddBlock(d, "hold", "ZeroOrderHold", {{"period", 0.01}});
  d.Connect("sine.y", "error.u1");
  d.Connect("ref.y", "error.u2");
  d.Connect("x.y", "error.u3");
  d.Connect("error.y", "relay.u");
  d.Connect("relay.y", "limit.u");
  d.Connect("limit.y", "x.u");
  d.Connect("x.y", "hold.u");
  return d;
}

void ExpectNoAllocationDuringRun(const std::string& solver) {
  CompiledModel model = CompiledModel::Compile(EverythingLoop());
  SimulatorConfig config;
  config.solver = solver;
  config.stop = 1.0;
  config.step = 1e-3;
  config.output_step = 1e-2;
  Simulator simulator(model, config, {{"x.y", -1, "x"}, {"hold.y", -1, "held"}});
  const long before = testing::AllocationCount();
  const RunStats stats = simulator.Run();
  const long during = testing::AllocationCount() - before;
  EXPECT_EQ(during, 0) << solver;
  EXPECT_GT(stats.events, 0) << solver << ": the loop should have crossed zero";
  EXPECT_EQ(simulator.log().rows(), 101u);
}

TEST(Allocations, NoneDuringAFixedStepRun) {
  ExpectNoAllocationDuringRun("euler");
  ExpectNoAllocationDuringRun("rk4");
}
TEST(Allocations, NoneDuringAnAdaptiveRun) {
  ExpectNoAllocationDuringRun("dopri5");
  ExpectNoAllocationDuringRun("cash_karp54");
}
TEST(Allocations, NoneDuringAStiffRun) { ExpectNoAllocationDuringRun("rosenbrock4"); }

// Every solver is covered above.
TEST(Allocations, CoverEverySolver) {
  EXPECT_EQ(SolverNames(),
            (std::vector<std::string>{"euler", "rk4", "dopri5", "cash_karp54", "rosenbrock4"}));
}

TEST(Allocations, TheCounterSeesAllocations) {
  const long before = testing::AllocationCount();
  auto* p = new std::vector<double>(100);
  delete p;
  EXPECT_GE(testing::AllocationCount() - before, 2);
}

}  // namespace
}  // namespace blocksim
