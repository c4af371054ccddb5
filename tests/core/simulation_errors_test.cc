// A run that cannot go on stops with an error naming the block, the state or port, and the time,
// and keeps what it logged up to then.

#include <gtest/gtest.h>

#include <cmath>

#include "tests/core/diagram_runner.h"

namespace blocksim {
namespace {

using testing::AddBlock;

// y = 1 / (t0 - t): finite before t0, infinite at it.
class Pole final : public Block {
 public:
  explicit Pole(double t0) : Block("Pole"), t0_(t0) {
    DeclareOutput("y", 1, "", Feedthrough::None());
  }
  void CalcOutput(int, const Context& context, VectorRef y) const override {
    y[0] = context.time() >= t0_ ? std::numeric_limits<double>::infinity()
                                 : 1 / (t0_ - context.time());
  }

 private:
  double t0_;
};

// x' = x^2, x(0) = 1: x = 1 / (1 - t) blows up at t = 1.
class Blowup final : public Block {
 public:
  Blowup() : Block("Blowup") {
    DeclareOutput("x", 1, "", Feedthrough::None());
    DeclareContinuousState(Eigen::VectorXd::Ones(1), {"x"});
  }
  void CalcOutput(int, const Context& context, VectorRef y) const override {
    y[0] = context.continuous_state()[0];
  }
  void CalcDerivatives(const Context& context, VectorRef dx) const override {
    dx[0] = context.continuous_state()[0] * context.continuous_state()[0];
  }
};

TEST(SimulationErrors, InfiniteOutputNamesBlockPortAndTime) {
  Diagram d("pole");
  d.Add<Pole>("pole", 0.5);
  CompiledModel model = CompiledModel::Compile(std::move(d));
  Simulator simulator(model, SimulatorConfig{.solver = "rk4", .stop = 1.0, .step = 0.1},
                      {{"pole.y", -1, "y"}});
  try {
    simulator.Run();
    FAIL() << "expected a simulation error";
  } catch (const SimulationError& error) {
    EXPECT_NE(std::string(error.what()).find("block 'pole' output 'y' is inf at t = 0.5"),
              std::string::npos)
        << error.what();
    EXPECT_DOUBLE_EQ(error.time(), 0.5);
  }
  // Rows up to the failure are kept: t = 0, 0.1, ..., 0.4.
  EXPECT_EQ(simulator.log().rows(), 5u);
}

TEST(SimulationErrors, NanMadeInsideAStepNamesTheBlockThatMadeIt) {
  // x' = d / d with d = t - 0.05: 0/0 only at t = 0.05, the midpoint stage of rk4's first step
  // of 0.1, so the NaN reaches x by t = 0.1 while every major step sees finite outputs.
  Diagram d("nan");
  AddBlock(d, "clock", "Clock");
  AddBlock(d, "c", "Constant", {{"value", 0.05}});
  AddBlock(d, "d", "Sum", {{"signs", std::string("+-")}});
  AddBlock(d, "ratio", "Product", {{"ops", std::string("*/")}});
  AddBlock(d, "x", "Integrator");
  d.Connect("clock.y", "d.u1");
  d.Connect("c.y", "d.u2");
  d.Connect("d.y", "ratio.u1");
  d.Connect("d.y", "ratio.u2");
  d.Connect("ratio.y", "x.u");
  CompiledModel model = CompiledModel::Compile(std::move(d));
  Simulator simulator(model, SimulatorConfig{.solver = "rk4", .stop = 1.0, .step = 0.1}, {});
  try {
    simulator.Run();
    FAIL() << "expected a simulation error";
  } catch (const SimulationError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("block 'ratio' output 'y' became non-finite at t = 0.05"),
              std::string::npos)
        << message;
    EXPECT_NE(message.find("block 'x' state"), std::string::npos) << message;
  }
}

TEST(SimulationErrors, StepSizeUnderflowNamesTheFastestState) {
  Diagram d("blowup");
  d.Add<Blowup>("runaway");
  CompiledModel model = CompiledModel::Compile(std::move(d));
  Simulator simulator(
      model,
      SimulatorConfig{.solver = "dopri5", .stop = 2.0, .step = 1e-3, .rtol = 1e-8, .atol = 1e-10},
      {});
  try {
    simulator.Run();
    FAIL() << "expected a simulation error";
  } catch (const SimulationError& error) {
    const std::string what = error.what();
    // Either the step size underflows or the state overflows first; both name the state.
    EXPECT_NE(what.find("block 'runaway' state 'x'"), std::string::npos) << what;
    EXPECT_NEAR(error.time(), 1.0, 1e-3) << what;
  }
}

TEST(SimulationErrors, BadSettingsAreRejectedBeforeTheRun) {
  Diagram d("x");
  AddBlock(d, "x", "Integrator");
  AddBlock(d, "zero", "Constant", {{"value", 0.0}});
  d.Connect("zero.y", "x.u");
  CompiledModel model = CompiledModel::Compile(std::move(d));
  EXPECT_THROW(Simulator(model, SimulatorConfig{.stop = -1}, {}), Error);
  EXPECT_THROW(Simulator(model, SimulatorConfig{.step = 0}, {}), Error);
  // max-step 0 means (stop - start) / 50, as docs/diagram-format.md says.
  EXPECT_DOUBLE_EQ(
      Simulator(model, SimulatorConfig{.stop = 5, .max_step = 0}, {}).config().max_step, 0.1);
  try {
    Simulator(model, SimulatorConfig{}, {{"x.nothing", -1, ""}});
    FAIL() << "expected an error";
  } catch (const CompileError& error) {
    EXPECT_NE(std::string(error.what()).find("block 'x' has no output 'nothing'"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace blocksim
