// Output ports that no input reads (logged signals, performance indices, ports left open) are
// computed only where they are needed: at the rows the log records, and at the run's end.

#include <gtest/gtest.h>

#include "tests/core/diagram_runner.h"

namespace blocksim {
namespace {

using testing::AddBlock;

// The clock's time on two ports, counting how often each is computed.
class CountingClock final : public Block {
 public:
  CountingClock(int* read_calls, int* unread_calls)
      : Block("CountingClock"), read_calls_(read_calls), unread_calls_(unread_calls) {
    DeclareOutput("read", 1, "s", Feedthrough::None());
    DeclareOutput("unread", 1, "s", Feedthrough::None());
  }
  void CalcOutput(int port, const Context& context, VectorRef y) const override {
    ++*(port == 0 ? read_calls_ : unread_calls_);
    y[0] = context.time();
  }

 private:
  int* read_calls_;
  int* unread_calls_;
};

// rk4 with h = 1e-3 over 1 s evaluates the read port at least three times a step (its stages
// k2, k3 and k4 are points of their own; k1 is the last step's end, evaluated once): 3000 times
// or more. A log every 0.1 s has 11 rows, and the unread port is computed once for each, where
// its value is the row's time.
TEST(UnreadOutputs, AreComputedAtLogRowsOnly) {
  int read_calls = 0, unread_calls = 0;
  Diagram d("counting");
  d.Add<CountingClock>("clock", &read_calls, &unread_calls);
  AddBlock(d, "x", "Integrator");
  d.Connect("clock.read", "x.u");
  CompiledModel model = CompiledModel::Compile(std::move(d));
  Simulator simulator(
      model, SimulatorConfig{.solver = "rk4", .stop = 1.0, .step = 1e-3, .output_step = 0.1},
      {{"clock.unread", -1, "t"}});
  simulator.Run();
  EXPECT_GE(read_calls, 3000);
  EXPECT_EQ(unread_calls, 11);
  const SignalLog& log = simulator.log();
  ASSERT_EQ(log.rows(), 11u);
  for (size_t row = 0; row < log.rows(); ++row) {
    EXPECT_DOUBLE_EQ(log.value(row, 0), log.times()[row]) << row;
  }
  // At the end the unread port holds the final time, as SignalValue reads it; x = int t = 1/2.
  EXPECT_DOUBLE_EQ(simulator.SignalValue(model.FindSignal("clock.unread")), 1.0);
  EXPECT_NEAR(simulator.SignalValue(model.FindSignal("x.y")), 0.5, 1e-12);
}

}  // namespace
}  // namespace blocksim
