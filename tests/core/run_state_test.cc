// One compiled model, many runs: a run state resets to the same results, tunable parameters
// change per run without a new compile, and runs on several threads share one model.

#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "tests/core/diagram_runner.h"

namespace blocksim {
namespace {

using testing::AddBlock;

// x' = u - k x with u a unit step at t = 0 and x(0) = x0:
//   x(t) = 1/k + (x0 - 1/k) e^(-k t).
Diagram FirstOrderLag() {
  Diagram d("lag");
  AddBlock(d, "u", "Step", {{"time", 0.0}, {"before", 0.0}, {"after", 1.0}});
  AddBlock(d, "error", "Sum", {{"signs", std::string("+-")}});
  AddBlock(d, "x", "Integrator");
  AddBlock(d, "k", "Gain", {{"k", 2.0}});
  d.Connect("u.y", "error.u1");
  d.Connect("k.y", "error.u2");
  d.Connect("error.y", "x.u");
  d.Connect("x.y", "k.u");
  return d;
}

double Lag(double k, double x0, double t) { return 1 / k + (x0 - 1 / k) * std::exp(-k * t); }

SimulatorConfig OneSecond() {
  SimulatorConfig config;
  config.stop = 1.0;
  config.step = 1e-3;
  config.output_step = 1e-2;
  return config;
}

const std::vector<LogRequest> kLogX = {{"x.y", -1, "x"}};

// Every time and value equal, bit for bit.
void ExpectSameLog(const SignalLog& a, const SignalLog& b) {
  ASSERT_EQ(a.rows(), b.rows());
  ASSERT_EQ(a.columns(), b.columns());
  for (size_t row = 0; row < a.rows(); ++row) {
    ASSERT_EQ(a.times()[row], b.times()[row]) << "row " << row;
    for (size_t column = 0; column < a.columns(); ++column) {
      ASSERT_EQ(a.value(row, column), b.value(row, column)) << "row " << row;
    }
  }
}

SignalLog RunWithGain(const CompiledModel& model, double k) {
  Simulator simulator(model, OneSecond(), kLogX);
  simulator.state().SetParameter("k", "k", k);
  simulator.Run();
  return simulator.log();
}

TEST(RunState, ARerunGivesTheSameResults) {
  const CompiledModel model = CompiledModel::Compile(FirstOrderLag());
  Simulator simulator(model, OneSecond(), kLogX);
  simulator.Run();
  const SignalLog first = simulator.log();
  simulator.Run();
  ExpectSameLog(first, simulator.log());
  EXPECT_NEAR(testing::FinalValue(first, "x"), Lag(2, 0, 1), 1e-10);
}

TEST(RunState, ATunedGainChangesTheRunNotTheModel) {
  const CompiledModel model = CompiledModel::Compile(FirstOrderLag());
  const SignalLog tuned = RunWithGain(model, 5.0);
  EXPECT_NEAR(testing::FinalValue(tuned, "x"), Lag(5, 0, 1), 1e-10);
  // The model still holds the compiled gain: a fresh run sees k = 2.
  Simulator fresh(model, OneSecond(), kLogX);
  fresh.Run();
  EXPECT_NEAR(testing::FinalValue(fresh.log(), "x"), Lag(2, 0, 1), 1e-10);
  // Clearing the tuning of a run gives the compiled results again.
  Simulator cleared(model, OneSecond(), kLogX);
  cleared.state().SetParameter("k", "k", 5.0);
  cleared.state().ClearParameters();
  cleared.Run();
  ExpectSameLog(fresh.log(), cleared.log());
}

TEST(RunState, ATunedInitialStateStartsTheRunThere) {
  const CompiledModel model = CompiledModel::Compile(FirstOrderLag());
  Simulator simulator(model, OneSecond(), kLogX);
  simulator.state().SetParameter("x", "x0", 3.0);
  simulator.Run();
  EXPECT_EQ(simulator.log().value(0, 0), 3.0);
  EXPECT_NEAR(testing::FinalValue(simulator.log(), "x"), Lag(2, 3, 1), 1e-10);
}

TEST(RunState, RunsOnTwoThreadsMatchRunsOnOne) {
  const CompiledModel model = CompiledModel::Compile(FirstOrderLag());
  const SignalLog alone_slow = RunWithGain(model, 0.5);
  const SignalLog alone_fast = RunWithGain(model, 8.0);
  SignalLog slow{{}}, fast{{}};
  // Each thread runs several times so that the two runs overlap in time.
  std::thread a([&] {
    for (int i = 0; i < 20; ++i) slow = RunWithGain(model, 0.5);
  });
  std::thread b([&] {
    for (int i = 0; i < 20; ++i) fast = RunWithGain(model, 8.0);
  });
  a.join();
  b.join();
  ExpectSameLog(alone_slow, slow);
  ExpectSameLog(alone_fast, fast);
  EXPECT_NEAR(testing::FinalValue(slow, "x"), Lag(0.5, 0, 1), 1e-10);
  EXPECT_NEAR(testing::FinalValue(fast, "x"), Lag(8, 0, 1), 1e-10);
}

// `set` throws a ParameterError whose message holds `fragment`.
template <class Set>
void ExpectRefused(Set&& set, const std::string& fragment) {
  try {
    set();
    ADD_FAILURE() << "expected a ParameterError with '" << fragment << "'";
  } catch (const ParameterError& e) {
    EXPECT_NE(e.message().find(fragment), std::string::npos) << e.message();
  }
}

TEST(RunState, RefusesWhatARunCannotChange) {
  Diagram diagram = FirstOrderLag();
  // A block built in C++ without the registry has no recipe.
  diagram.Add("bare", StandardBlocks().Make("Constant", {{"value", 1.0}}));
  const CompiledModel model = CompiledModel::Compile(std::move(diagram));
  RunState state(model);
  ExpectRefused([&] { state.SetParameter("nothere", "k", 1.0); }, "no block 'nothere'");
  ExpectRefused([&] { state.SetParameter("k", "gain", 1.0); }, "has no parameter 'gain'");
  ExpectRefused([&] { state.SetParameter("k", "width", 2.0); }, "is structural");
  ExpectRefused([&] { state.SetParameter("k", "k", std::nan("")); }, "must be finite");
  ExpectRefused([&] { state.SetParameter("bare", "value", 2.0); }, "without the registry");
}

}  // namespace
}  // namespace blocksim
