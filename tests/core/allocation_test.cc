// No heap allocation in the simulation loop: after setup, a whole run of an ADRC-sized loop with
// events, sample hits and an output grid allocates nothing.

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include "tests/core/diagram_runner.h"

namespace {
std::atomic<long> allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  ++allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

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
  const long before = allocations.load();
  const RunStats stats = simulator.Run();
  const long during = allocations.load() - before;
  EXPECT_EQ(during, 0) << solver;
  EXPECT_GT(stats.events, 0) << solver << ": the loop should have crossed zero";
  EXPECT_EQ(simulator.log().rows(), 101u);
}

TEST(Allocations, NoneDuringAFixedStepRun) { ExpectNoAllocationDuringRun("rk4"); }
TEST(Allocations, NoneDuringAnAdaptiveRun) { ExpectNoAllocationDuringRun("dopri5"); }

TEST(Allocations, TheCounterSeesAllocations) {
  const long before = allocations.load();
  auto* p = new std::vector<double>(100);
  delete p;
  EXPECT_GE(allocations.load() - before, 2);
}

}  // namespace
}  // namespace blocksim
