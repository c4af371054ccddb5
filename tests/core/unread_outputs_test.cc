// Output ports that no input reads are computed only where they are needed: the logged ones at
// the rows the log records, a port left open and not logged at the run's end only, and every
// one of them at the run's end, so that its final value can be read.

#include <gtest/gtest.h>

#include "tests/core/diagram_runner.h"

namespace blocksim {
namespace {

using testing::AddBlock;

// The clock's time on three ports, counting how often each is computed.
class CountingClock final : public Block {
 public:
  explicit CountingClock(int* calls) : Block("CountingClock"), calls_(calls) {
    DeclareOutput("read", 1, "s", Feedthrough::None());
    DeclareOutput("logged", 1, "s", Feedthrough::None());
    DeclareOutput("open", 1, "s", Feedthrough::None());
  }
  void CalcOutput(int port, const Context& context, VectorRef y) const override {
    ++calls_[port];
    y[0] = context.time();
  }

 private:
  int* calls_;
};

// rk4 with h = 1e-3 over 1 s evaluates the read port at least three times a step (its stages
// k2, k3 and k4 are points of their own; k1 is the last step's end, evaluated once): 3000 times
// or more. A log every 0.1 s has 11 rows: the logged port is computed once for each, where its
// value is the row's time, and once more at the run's end, as is the open port, only then.
TEST(UnreadOutputs, AreComputedAtLogRowsOnlyIfLogged) {
  int calls[3] = {0, 0, 0};
  Diagram d("counting");
  d.Add<CountingClock>("clock", calls);
  AddBlock(d, "x", "Integrator");
  d.Connect("clock.read", "x.u");
  CompiledModel model = CompiledModel::Compile(std::move(d));
  Simulator simulator(
      model, SimulatorConfig{.solver = "rk4", .stop = 1.0, .step = 1e-3, .output_step = 0.1},
      {{"clock.logged", -1, "t"}});
  simulator.Run();
  EXPECT_GE(calls[0], 3000);
  EXPECT_EQ(calls[1], 11 + 1);
  EXPECT_EQ(calls[2], 1);
  const SignalLog& log = simulator.log();
  ASSERT_EQ(log.rows(), 11u);
  for (size_t row = 0; row < log.rows(); ++row) {
    EXPECT_DOUBLE_EQ(log.value(row, 0), log.times()[row]) << row;
  }
  // At the end every port holds the final time, as SignalValue reads it; x = int t = 1/2.
  EXPECT_DOUBLE_EQ(simulator.SignalValue(model.FindSignal("clock.logged")), 1.0);
  EXPECT_DOUBLE_EQ(simulator.SignalValue(model.FindSignal("clock.open")), 1.0);
  EXPECT_NEAR(simulator.SignalValue(model.FindSignal("x.y")), 0.5, 1e-12);
}

}  // namespace
}  // namespace blocksim
