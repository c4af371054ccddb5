// No heap allocation in the simulation loop: after setup, a whole run of an ADRC-sized loop with
// events, sample hits and an output grid allocates nothing.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "tests/core/allocation_counter.h"
#include "tests/core/diagram_runner.h"

namespace blocksim {
namespace {

using testing::AddBlock;

// A relay tracking a sine plus a step, through a saturation, with a sampled hold: time events,
// zero crossings, sample hits and the output grid all in one loop, each of its blocks' names
// starting with `prefix`.
void AddEverythingLoop(Diagram& d, const std::string& prefix, double frequency) {
  const auto name = [&](const std::string& block) { return prefix + block; };
  AddBlock(d, name("sine"), "Sine", {{"amplitude", 1.0}, {"frequency", frequency}});
  AddBlock(d, name("ref"), "Step", {{"time", 0.3}, {"before", 0.0}, {"after", 0.2}});
  AddBlock(d, name("error"), "Sum", {{"signs", std::string("++-")}});
  AddBlock(d, name("relay"), "Sign");
  AddBlock(d, name("limit"), "Saturation", {{"lower", -0.5}, {"upper", 0.5}});
  AddBlock(d, name("x"), "Integrator");
  AddBlock(d, name("hold"), "ZeroOrderHold", {{"period", 0.01}});
  d.Connect(name("sine.y"), name("error.u1"));
  d.Connect(name("ref.y"), name("error.u2"));
  d.Connect(name("x.y"), name("error.u3"));
  d.Connect(name("error.y"), name("relay.u"));
  d.Connect(name("relay.y"), name("limit.u"));
  d.Connect(name("limit.y"), name("x.u"));
  d.Connect(name("x.y"), name("hold.u"));
}

// One loop, or (`parts`) two that no signal joins, so that a fixed-step run takes each part
// past its events alone (docs/engine.md, "Events local to their part").
void ExpectNoAllocationDuringRun(const std::string& solver, bool parts = false) {
  Diagram d("loop");
  AddEverythingLoop(d, "", 2 * M_PI);
  if (parts) AddEverythingLoop(d, "other_", 5.0);
  CompiledModel model = CompiledModel::Compile(std::move(d));
  ASSERT_EQ(model.parts().size(), parts ? 2u : 0u);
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
TEST(Allocations, NoneDuringAFixedStepRunOfTwoParts) {
  ExpectNoAllocationDuringRun("euler", true);
  ExpectNoAllocationDuringRun("rk4", true);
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
