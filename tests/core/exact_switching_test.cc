// Switches located to the event tolerance wherever they fall: on the step grid, just after a
// grid point, off it, and at the same instant as a Step's switch or a sample hit; for Sign and
// both limits of Saturation, with every solver. Each threshold is crossed by a signal linear in
// t (the clock, or an integrated constant, which every solver integrates exactly), so the closed
// forms below hold up to the location and rounding.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <ostream>
#include <string>
#include <tuple>

#include "tests/core/diagram_runner.h"

namespace blocksim {
namespace {

using testing::AddBlock;
using testing::FinalValue;
using testing::RunDiagram;

constexpr double kStop = 1.0;
constexpr double kStep = 1e-3;        // the fixed solvers' grid; 0.5 is on it
constexpr double kTolerance = 1e-10;  // the default event tolerance
constexpr double kOffGrid = 0.123456789;

// Where the threshold lies and what else happens there.
struct Placement {
  std::string name;
  double threshold;
  enum Other { kGridMark, kNothing, kStepSwitch, kSampleHit } other;
};

// The "grid" for an adaptive solver is a major step it must take: a sample hit at 0.5 (a hold
// with period 0.25), which is on the fixed solvers' grid as well.
const Placement kPlacements[] = {
    {"OnGrid", 0.5, Placement::kGridMark},
    {"After1e12", 0.5 + 1e-12, Placement::kGridMark},
    {"After1e11", 0.5 + 1e-11, Placement::kGridMark},
    {"After1e10", 0.5 + 1e-10, Placement::kGridMark},
    {"After1e9", 0.5 + 1e-9, Placement::kGridMark},
    {"OffGrid", kOffGrid, Placement::kNothing},
    {"WithStep", kOffGrid, Placement::kStepSwitch},
    {"WithSampleHit", kOffGrid, Placement::kSampleHit},
};

void PrintTo(const Placement& placement, std::ostream* out) { *out << placement.name; }

// The signal s(t) = direction * t, from the clock or from an integrated constant.
void AddLinearSignal(Diagram& d, bool integrated, double direction) {
  if (integrated) {
    AddBlock(d, "slope", "Constant", {{"value", std::vector<double>{direction}}});
    AddBlock(d, "s", "Integrator");
    d.Connect("slope.y", "s.u");
  } else {
    AddBlock(d, "clock", "Clock");
    AddBlock(d, "s", "Gain", {{"k", direction}});
    d.Connect("clock.y", "s.u");
  }
}

void AddOtherEvent(Diagram& d, const Placement& placement) {
  switch (placement.other) {
    case Placement::kGridMark:
    case Placement::kSampleHit:
      AddBlock(d, "hold", "ZeroOrderHold",
               {{"period", placement.other == Placement::kGridMark ? 0.25 : placement.threshold}});
      d.Connect("s.y", "hold.u");
      break;
    case Placement::kStepSwitch:
      // A switch that matters: its integral is checked too.
      AddBlock(d, "step", "Step", {{"time", placement.threshold}, {"before", 0.0}, {"after", 1.0}});
      AddBlock(d, "step_area", "Integrator");
      d.Connect("step.y", "step_area.u");
      break;
    case Placement::kNothing:
      break;
  }
}

SimulatorConfig Config(const std::string& solver) {
  SimulatorConfig config;
  config.solver = solver;
  config.stop = kStop;
  config.step = kStep;
  config.rtol = 1e-9;
  config.atol = 1e-12;
  config.event_tolerance = kTolerance;
  return config;
}

using Case = std::tuple<std::string, Placement, bool>;  // solver, placement, integrated signal

class ExactSwitching : public ::testing::TestWithParam<Case> {
 protected:
  const std::string& solver() const { return std::get<0>(GetParam()); }
  const Placement& placement() const { return std::get<1>(GetParam()); }
  bool integrated() const { return std::get<2>(GetParam()); }
};

TEST_P(ExactSwitching, SignSwitchesAtTheThreshold) {
  // y = sgn(t - c): its integral over [0, 1] is (1 - c) - c, and it first reads +1 at c.
  const double c = placement().threshold;
  Diagram d("sign");
  AddLinearSignal(d, integrated(), 1.0);
  AddBlock(d, "c", "Constant", {{"value", std::vector<double>{c}}});
  AddBlock(d, "error", "Sum", {{"signs", std::string("+-")}});
  AddBlock(d, "sign", "Sign");
  AddBlock(d, "area", "Integrator");
  d.Connect("s.y", "error.u1");
  d.Connect("c.y", "error.u2");
  d.Connect("error.y", "sign.u");
  d.Connect("sign.y", "area.u");
  AddOtherEvent(d, placement());
  std::vector<LogRequest> logs = {{"sign.y", -1, "sign"}, {"area.y", -1, "area"}};
  if (placement().other == Placement::kStepSwitch) logs.push_back({"step_area.y", -1, "step"});
  const auto result = RunDiagram(std::move(d), Config(solver()), logs);

  // The jump of 2 held for at most one tolerance, and rounding in the signal's integration.
  EXPECT_NEAR(FinalValue(result.log, "area"), 1 - 2 * c, 2 * kTolerance + 1e-12);
  const int sign = result.log.FindColumn("sign");
  double first_positive = kNever;
  for (size_t row = 0; row < result.log.rows(); ++row) {
    EXPECT_NE(result.log.value(row, sign), 0.0) << "at t = " << result.log.times()[row];
    if (result.log.value(row, sign) > 0) {
      first_positive = std::min(first_positive, result.log.times()[row]);
    }
  }
  EXPECT_GE(first_positive, c - 1e-13);
  EXPECT_LE(first_positive, c + kTolerance + 1e-13);
  if (placement().other == Placement::kStepSwitch) {
    EXPECT_NEAR(FinalValue(result.log, "step"), 1 - c, 1e-12);
  }
}

// sat(s) against its closed form at every logged point, including the output grid's points
// inside steps, where the mode held since the step's start decides the branch.
void CheckSaturation(const Case& param, double direction) {
  const auto& [solver, placement, integrated] = param;
  const double c = placement.threshold;
  Diagram d("saturation");
  AddLinearSignal(d, integrated, direction);
  // Rising s = t meets upper = c; falling s = -t meets lower = -c.
  const double lower = direction > 0 ? -1.0 : -c;
  const double upper = direction > 0 ? c : 1.0;
  AddBlock(d, "limit", "Saturation", {{"lower", lower}, {"upper", upper}});
  AddBlock(d, "area", "Integrator");
  d.Connect("s.y", "limit.u");
  d.Connect("limit.y", "area.u");
  AddOtherEvent(d, placement);
  SimulatorConfig config = Config(solver);
  config.output_step = kStep / 10;
  const auto result =
      RunDiagram(std::move(d), config, {{"limit.y", -1, "y"}, {"area.y", -1, "area"}});
  ASSERT_GT(result.log.rows(), 1000u);
  const int y = result.log.FindColumn("y");
  double worst = 0;
  for (size_t row = 0; row < result.log.rows(); ++row) {
    const double t = result.log.times()[row];
    const double expected = std::clamp(direction * t, lower, upper);
    worst = std::max(worst, std::abs(result.log.value(row, y) - expected));
  }
  // Between the crossing and the located switch s passes the limit by at most one tolerance.
  EXPECT_LE(worst, kTolerance + 1e-12);
  // The integral of the clipped ramp, c^2/2 + c (1 - c), to the solver's own error: none for the
  // higher-order solvers on a piecewise linear integrand, except rosenbrock4 on the clock, whose
  // time derivative is a forward difference (about 1e-6 on the unclipped ramp as well); Euler's
  // left sums are O(h) off.
  const double own_error = solver == "euler"                        ? kStep
                           : solver == "rosenbrock4" && !integrated ? 2e-6
                                                                    : 1e-11;
  const double area = direction * (c * c / 2 + c * (1 - c));
  EXPECT_NEAR(FinalValue(result.log, "area"), area, own_error);
}

TEST_P(ExactSwitching, SaturationHoldsItsUpperLimitFromTheCrossing) {
  CheckSaturation(GetParam(), 1.0);
}

TEST_P(ExactSwitching, SaturationHoldsItsLowerLimitFromTheCrossing) {
  CheckSaturation(GetParam(), -1.0);
}

INSTANTIATE_TEST_SUITE_P(AllSolvers, ExactSwitching,
                         ::testing::Combine(::testing::Values("euler", "rk4", "dopri5",
                                                              "cash_karp54", "rosenbrock4"),
                                            ::testing::ValuesIn(kPlacements), ::testing::Bool()),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return std::get<0>(info.param) + "_" + std::get<1>(info.param).name +
                                  (std::get<2>(info.param) ? "_Integrated" : "_Clock");
                         });

// The relay oscillator x'' = -sgn(x), x(0) = 1: zero crossings at (2k + 1) sqrt(2) (see
// events_test.cc), with every solver. Euler's own error moves them: its parabola
// x_n = 1 - h^2 n (n - 1) / 2 reaches 0 about h / 2 late, and each swing, started from a late
// and too fast crossing, adds a lag of the order of h.
TEST(RelaySwitching, EverySolverSwitchesAtTheClosedFormTimes) {
  for (const std::string solver : {"euler", "rk4", "dopri5", "cash_karp54", "rosenbrock4"}) {
    Diagram d("relay");
    AddBlock(d, "v", "Integrator");
    AddBlock(d, "x", "Integrator", {{"x0", 1.0}});
    AddBlock(d, "relay", "Sign");
    AddBlock(d, "minus", "Gain", {{"k", -1.0}});
    d.Connect("v.y", "x.u");
    d.Connect("x.y", "relay.u");
    d.Connect("relay.y", "minus.u");
    d.Connect("minus.y", "v.u");
    SimulatorConfig config = Config(solver);
    config.stop = 8;
    config.rtol = 1e-11;
    config.atol = 1e-13;
    const auto result = RunDiagram(std::move(d), config, {{"relay.y", -1, "relay"}});
    std::vector<double> switches;
    for (size_t row = 1; row < result.log.rows(); ++row) {
      if (result.log.value(row, 0) != result.log.value(row - 1, 0)) {
        switches.push_back(result.log.times()[row]);
      }
    }
    ASSERT_EQ(switches.size(), 3u) << solver;  // 7 sqrt(2) = 9.9 > 8
    for (size_t k = 0; k < switches.size(); ++k) {
      const double allowed = solver == "euler" ? 4 * kStep * (k + 1) : 1e-8;
      EXPECT_NEAR(switches[k], (2.0 * k + 1) * std::sqrt(2.0), allowed) << solver << " " << k;
    }
  }
}

// A true slide: x' = -sgn(x), x(0) = 1 reaches 0 at t = 1 and stays there, with neither side of
// sgn holding (each sends x back across). The run must not stall at one switch per tolerance;
// x stays within the sliding chatter, one tolerance's worth of travel.
TEST(Sliding, RelayDrivenToItsSurfaceSlidesWithoutStalling) {
  for (const std::string solver : {"euler", "rk4", "dopri5", "cash_karp54", "rosenbrock4"}) {
    Diagram d("slide");
    AddBlock(d, "x", "Integrator", {{"x0", 1.0}});
    AddBlock(d, "relay", "Sign");
    AddBlock(d, "minus", "Gain", {{"k", -1.0}});
    d.Connect("x.y", "relay.u");
    d.Connect("relay.y", "minus.u");
    d.Connect("minus.y", "x.u");
    SimulatorConfig config = Config(solver);
    config.stop = 3;
    const auto result = RunDiagram(std::move(d), config, {{"x.y", -1, "x"}});
    // Fixed steps: 3000 grid steps and at most one short step back onto the surface per step.
    EXPECT_LT(result.stats.steps, 6100) << solver;
    for (size_t row = 0; row < result.log.rows(); ++row) {
      const double t = result.log.times()[row];
      EXPECT_NEAR(result.log.value(row, 0), std::max(1 - t, 0.0), 2 * kTolerance)
          << solver << " t = " << t;
    }
  }
}

// Coulomb friction sticking: v' = F - mu sgn(v) with F = 0.5 < mu = 1, v(0) = 1: v decelerates at
// 0.5 until it stops at t = 2, then sticks. While it slides the friction takes its middle
// value 0, so v creeps by F times a step before the next switch brings it back: the bound.
TEST(Sliding, CoulombFrictionSticksWithoutStalling) {
  for (const std::string solver : {"rk4", "dopri5", "rosenbrock4"}) {
    Diagram d("friction");
    AddBlock(d, "force", "Constant", {{"value", std::vector<double>{0.5}}});
    AddBlock(d, "v", "Integrator", {{"x0", 1.0}});
    AddBlock(d, "sgn", "Sign");
    AddBlock(d, "net", "Sum", {{"signs", std::string("+-")}});
    d.Connect("v.y", "sgn.u");
    d.Connect("force.y", "net.u1");
    d.Connect("sgn.y", "net.u2");
    d.Connect("net.y", "v.u");
    SimulatorConfig config = Config(solver);
    config.stop = 3;
    config.max_step = kStep;
    const auto result = RunDiagram(std::move(d), config, {{"v.y", -1, "v"}});
    EXPECT_LT(result.stats.steps, 6100) << solver;
    for (size_t row = 0; row < result.log.rows(); ++row) {
      const double t = result.log.times()[row];
      EXPECT_NEAR(result.log.value(row, 0), std::max(1 - 0.5 * t, 0.0), 0.5 * kStep + 1e-9)
          << solver << " t = " << t;
    }
  }
}

}  // namespace
}  // namespace blocksim
