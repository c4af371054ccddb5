// Every solver against analytic solutions, and the fixed-step solvers' orders of convergence.

#include <gtest/gtest.h>

#include <cmath>

#include "tests/core/decay_diagram.h"
#include "tests/core/diagram_runner.h"

namespace blocksim {
namespace {

using testing::AddBlock;
using testing::Decay;
using testing::FinalValue;
using testing::RunDiagram;

// x'' = -x, x(0) = 1, x'(0) = 0: x = cos t, x' = -sin t.
Diagram Oscillator() {
  Diagram d("oscillator");
  AddBlock(d, "v", "Integrator", {{"x0", 0.0}});
  AddBlock(d, "x", "Integrator", {{"x0", 1.0}});
  AddBlock(d, "minus", "Gain", {{"k", -1.0}});
  d.Connect("v.y", "x.u");
  d.Connect("x.y", "minus.u");
  d.Connect("minus.y", "v.u");
  return d;
}

// A first-order lag 1/(tau s + 1) driven by a unit step at t = 0.5: y = 1 - exp(-(t - 0.5)/tau).
Diagram LagStep(double tau) {
  Diagram d("lag");
  AddBlock(d, "step", "Step", {{"time", 0.5}, {"before", 0.0}, {"after", 1.0}});
  AddBlock(d, "lag", "TransferFunction",
           {{"numerator", std::vector<double>{1}}, {"denominator", std::vector<double>{tau, 1}}});
  d.Connect("step.y", "lag.u");
  return d;
}

SimulatorConfig Config(const std::string& solver, double stop, double step) {
  SimulatorConfig config;
  config.solver = solver;
  config.stop = stop;
  config.step = step;
  config.rtol = 1e-9;
  config.atol = 1e-12;
  return config;
}

double DecayError(const std::string& solver, double step) {
  const auto result = RunDiagram(Decay(), Config(solver, 2.0, step), {{"x.y", -1, "x"}});
  return std::abs(FinalValue(result.log, "x") - std::exp(-2.0));
}

struct SolverCase {
  std::string solver;
  double step;
  double bound;  // on the global error of x(2) for x' = -x and of x(2 pi) for the oscillator
};

class EverySolver : public ::testing::TestWithParam<SolverCase> {};

TEST_P(EverySolver, DecayMatchesExp) {
  const SolverCase& c = GetParam();
  EXPECT_LT(DecayError(c.solver, c.step), c.bound);
}

TEST_P(EverySolver, OscillatorMatchesCosAndSin) {
  const SolverCase& c = GetParam();
  const double stop = 2 * M_PI;
  const auto result = RunDiagram(Oscillator(), Config(c.solver, stop, c.step),
                                 {{"x.y", -1, "x"}, {"v.y", -1, "v"}});
  EXPECT_DOUBLE_EQ(result.log.times().back(), stop);
  EXPECT_NEAR(FinalValue(result.log, "x"), std::cos(stop), 4 * c.bound);
  EXPECT_NEAR(FinalValue(result.log, "v"), -std::sin(stop), 4 * c.bound);
}

TEST_P(EverySolver, AnOutputGridThatDoesNotDivideTheRunEndsAtStop) {
  // Grid 0, 0.3, ..., 1.8, then stop = 2 itself: x = exp(-2) there.
  auto config = Config(GetParam().solver, 2.0, GetParam().step);
  config.output_step = 0.3;
  const auto result = RunDiagram(Decay(), config, {{"x.y", -1, "x"}});
  ASSERT_EQ(result.log.rows(), 8u);
  EXPECT_DOUBLE_EQ(result.log.times()[6], 1.8);
  EXPECT_EQ(result.log.times().back(), 2.0);
  EXPECT_NEAR(FinalValue(result.log, "x"), std::exp(-2.0), 4 * GetParam().bound);
}

TEST_P(EverySolver, LagStepResponseMatchesExponential) {
  const SolverCase& c = GetParam();
  const double tau = 0.25;
  auto config = Config(c.solver, 2.0, c.step);
  config.output_step = 0.05;
  const auto result = RunDiagram(LagStep(tau), config, {{"lag.y", -1, "y"}});
  ASSERT_EQ(result.log.rows(), 41u);
  for (size_t row = 0; row < result.log.rows(); ++row) {
    const double t = result.log.times()[row];
    const double expected = t < 0.5 ? 0.0 : 1 - std::exp(-(t - 0.5) / tau);
    EXPECT_NEAR(result.log.value(row, 0), expected, 4 * c.bound) << "t = " << t;
  }
}

// Bounds: Euler's global error for x' = -x is about h t e^-t / 2 = 0.0135 at h = 0.1, t = 2;
// RK4's about h^4/120 per unit time (1e-8 at h = 0.05); the adaptive solvers meet rtol 1e-9
// with a few times that in accumulated error.
INSTANTIATE_TEST_SUITE_P(Solvers, EverySolver,
                         ::testing::Values(SolverCase{"euler", 1e-3, 1e-3},
                                           SolverCase{"rk4", 0.01, 1e-8},
                                           SolverCase{"dopri5", 0.01, 1e-7},
                                           SolverCase{"cash_karp54", 0.01, 1e-7},
                                           SolverCase{"rosenbrock4", 0.01, 1e-6}),
                         [](const auto& info) { return info.param.solver; });

TEST(Convergence, Rk4ErrorFallsSixteenfoldWhenTheStepHalves) {
  const double ratio = DecayError("rk4", 0.1) / DecayError("rk4", 0.05);
  EXPECT_NEAR(ratio, 16.0, 1.5);  // order 4: 2^4, up to higher-order terms
}

TEST(Convergence, EulerErrorFallsTwofoldWhenTheStepHalves) {
  const double ratio = DecayError("euler", 0.01) / DecayError("euler", 0.005);
  EXPECT_NEAR(ratio, 2.0, 0.05);  // order 1
}

TEST(StopTime, IsReachedExactlyWhenTheStepDoesNotDivideIt) {
  // 1.0 / 0.3 is not whole: the run must end with a short step at exactly 1.0.
  const auto result = RunDiagram(Decay(), Config("rk4", 1.0, 0.3), {{"x.y", -1, "x"}});
  EXPECT_EQ(result.log.times().back(), 1.0);
  EXPECT_NEAR(FinalValue(result.log, "x"), std::exp(-1.0), 1e-4);
}

TEST(Solvers, UnknownNameIsRejectedWithTheList) {
  CompiledModel model = CompiledModel::Compile(Decay());
  try {
    Simulator simulator(model, Config("ode45", 1, 0.1), {});
    FAIL() << "expected an error";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("unknown solver 'ode45'"), std::string::npos);
    EXPECT_NE(std::string(error.what()).find("dopri5"), std::string::npos);
  }
}

}  // namespace
}  // namespace blocksim
