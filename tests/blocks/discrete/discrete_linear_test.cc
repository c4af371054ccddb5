// The discrete-time linear blocks in whole diagrams, against their difference equations iterated
// by hand here, at sample hits with an offset that the solvers' steps do not divide: each runs
// with a fixed-step and an adaptive solver, and only the engine's sample hits put major steps on
// t_k = offset + k * period.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "blocks/discrete/discrete_filter.h"
#include "blocks/discrete/discrete_integrator.h"
#include "blocks/discrete/discrete_state_space.h"
#include "blocks/discrete/discrete_transfer_function.h"
#include "blocks/discrete/unit_delay.h"
#include "blocks/math/mux.h"
#include "blocks/sources/clock.h"
#include "blocks/sources/constant.h"
#include "blocks/sources/step.h"
#include "core/block_harness.h"
#include "tests/blocks/block_test_util.h"
#include "tests/core/diagram_runner.h"

namespace blocksim {
namespace {

using testing::RunDiagram;

constexpr double kPeriod = 0.1;
constexpr double kOffset = 0.05;
constexpr int kHits = 10;  // t_k = 0.05 .. 0.95 within a run to 1 s

double HitTime(int k) { return kOffset + k * kPeriod; }

template <class Settings>
Settings Sampled(Settings settings) {
  settings.period = kPeriod;
  settings.offset = kOffset;
  return settings;
}

class DiscreteDiagram : public ::testing::TestWithParam<std::string> {
 protected:
  // rk4 with a step of 0.03, which does not divide the hits, or dopri5.
  SimulatorConfig Settings() const {
    SimulatorConfig config;
    config.solver = GetParam();
    config.stop = 1;
    config.step = IsFixedStep(config.solver) ? 0.03 : 1e-3;
    return config;
  }

  // Runs `diagram`, logging `element` of output `port`, and checks the log against `expected`
  // (y[k] for k = 0 .. kHits - 1): `before` until the first hit, y[k] from t_k until t_(k+1).
  void ExpectHeldSequence(Diagram diagram, const std::string& port, int element,
                          const std::vector<double>& expected, double before) {
    const auto result = RunDiagram(std::move(diagram), Settings(), {{port, element, "y"}});
    int checked_hits = 0;
    for (size_t row = 0; row < result.log.rows(); ++row) {
      const double t = result.log.times()[row];
      const int k = static_cast<int>(std::floor((t - kOffset) / kPeriod + 1e-9));
      const double want = k < 0 ? before : expected.at(k);
      EXPECT_NEAR(result.log.value(row, 0), want, 1e-12) << "t = " << t;
      if (k >= 0 && std::abs(t - HitTime(k)) < 1e-12) ++checked_hits;
    }
    EXPECT_EQ(checked_hits, kHits);  // every hit was a logged major step
  }
};

TEST_P(DiscreteDiagram, TransferFunctionIsItsDifferenceEquation) {
  // H = (1 + 0.4 z^-1) / (2 - 1.8 z^-1 + 0.4 z^-2) on u = t:
  // 2 y[k] = u[k] + 0.4 u[k-1] + 1.8 y[k-1] - 0.4 y[k-2], from rest.
  Diagram d("dtf");
  d.Add<Clock>("clock");
  DiscreteTransferFunctionSettings s;
  s.numerator = {1, 0.4};
  s.denominator = {2, -1.8, 0.4};
  d.Add<DiscreteTransferFunction>("h", Sampled(s));
  d.Connect("clock.y", "h.u");
  std::vector<double> y;
  double u1 = 0, y1 = 0, y2 = 0;
  for (int k = 0; k < kHits; ++k) {
    const double u = HitTime(k);
    y.push_back((u + 0.4 * u1 + 1.8 * y1 - 0.4 * y2) / 2);
    u1 = u;
    y2 = y1;
    y1 = y.back();
  }
  ExpectHeldSequence(std::move(d), "h.y", 0, y, 0);
}

// FIR moving average (u[k] + u[k-1]) / 2 on u = (t, 1), from rest.
Diagram MovingAverageOfClockAndOne() {
  Diagram d("fir");
  d.Add<Clock>("clock");
  d.Add<Constant>("one", ConstantSettings{.value = {1}});
  d.Add<Mux>("mux", MuxSettings{.widths = {1, 1}});
  DiscreteFilterSettings fir;
  fir.numerator = {0.5, 0.5};
  fir.width = 2;
  d.Add<DiscreteFilter>("fir", Sampled(fir));
  d.Connect("clock.y", "mux.u1");
  d.Connect("one.y", "mux.u2");
  d.Connect("mux.y", "fir.u");
  return d;
}

TEST_P(DiscreteDiagram, FilterIsFirElementByElement) {
  // y1[k] = (t_k + t_(k-1)) / 2 with t_(-1) taken as 0; y2 = 1/2 at k = 0 and 1 after.
  std::vector<double> y1, y2;
  for (int k = 0; k < kHits; ++k) {
    y1.push_back((HitTime(k) + (k > 0 ? HitTime(k - 1) : 0)) / 2);
    y2.push_back(k == 0 ? 0.5 : 1);
  }
  ExpectHeldSequence(MovingAverageOfClockAndOne(), "fir.y", 0, y1, 0);
  ExpectHeldSequence(MovingAverageOfClockAndOne(), "fir.y", 1, y2, 0);
}

TEST_P(DiscreteDiagram, IirFilterOnAStepIsTheGeometricSum) {
  // y[k] = 0.5 u[k] + 0.5 y[k-1] on u = 1: y[k] = 1 - 0.5^(k+1).
  Diagram d("iir");
  d.Add<Constant>("one", ConstantSettings{.value = {1}});
  DiscreteFilterSettings iir;
  iir.numerator = {0.5};
  iir.denominator = {1, -0.5};
  d.Add<DiscreteFilter>("iir", Sampled(iir));
  d.Connect("one.y", "iir.u");
  std::vector<double> y;
  for (int k = 0; k < kHits; ++k) y.push_back(1 - std::pow(0.5, k + 1));
  ExpectHeldSequence(std::move(d), "iir.y", 0, y, 0);
}

TEST_P(DiscreteDiagram, UnitDelayShowsThePreviousSample) {
  // y[0] = x0 = -1 (and before the first hit), y[k] = u[k-1] = t_(k-1).
  Diagram d("delay");
  d.Add<Clock>("clock");
  UnitDelaySettings s;
  s.x0 = {-1};
  d.Add<UnitDelay>("z", Sampled(s));
  d.Connect("clock.y", "z.u");
  std::vector<double> y{-1};
  for (int k = 1; k < kHits; ++k) y.push_back(HitTime(k - 1));
  ExpectHeldSequence(std::move(d), "z.y", 0, y, -1);
}

TEST_P(DiscreteDiagram, StateSpaceIsItsRecursion) {
  // x[k+1] = A x[k] + B u[k], y[k] = C x[k] + D u[k], x[0] = (1, 0), u = t; iterated here.
  Diagram d("dss");
  d.Add<Clock>("clock");
  DiscreteStateSpaceSettings s;
  s.A = {0.9, 0.1, -0.2, 0.7};
  s.B = {0, 1};
  s.C = {1, 2};
  s.D = {0.5};
  s.x0 = {1, 0};
  d.Add<DiscreteStateSpace>("sys", Sampled(s));
  d.Connect("clock.y", "sys.u");
  double x1 = 1, x2 = 0;
  std::vector<double> y;
  for (int k = 0; k < kHits; ++k) {
    const double u = HitTime(k);
    y.push_back(x1 + 2 * x2 + 0.5 * u);
    const double next1 = 0.9 * x1 + 0.1 * x2;
    x2 = -0.2 * x1 + 0.7 * x2 + u;
    x1 = next1;
  }
  ExpectHeldSequence(std::move(d), "sys.y", 0, y, 1);  // C x0 before the first hit
}

// The three rules on u = 2 from x0 = 1 with T = 0.1: y[k] = 1 + 0.2 (k + now).
TEST_P(DiscreteDiagram, IntegratorRulesOnAConstant) {
  for (const auto& [method, now] : std::vector<std::pair<std::string, double>>{
           {"forward", 0}, {"backward", 1}, {"trapezoidal", 0.5}}) {
    SCOPED_TRACE(method);
    Diagram d("integrate");
    d.Add<Constant>("two", ConstantSettings{.value = {2}});
    DiscreteIntegratorSettings s;
    s.method = method;
    s.x0 = {1};
    d.Add<DiscreteIntegrator>("i", Sampled(s));
    d.Connect("two.y", "i.u");
    std::vector<double> y;
    for (int k = 0; k < kHits; ++k) y.push_back(1 + 0.2 * (k + now));
    ExpectHeldSequence(std::move(d), "i.y", 0, y, 1);
  }
}

TEST_P(DiscreteDiagram, IntegratorLimitHoldsWithoutWindup) {
  // Forward Euler of u = 1 (u = -1 from t = 0.5) with gain 1 and upper limit 0.25:
  // y = 0, 0.1, 0.2, 0.25, 0.25 at k = 0..4; u[4] = 1 (t_4 = 0.45), u[5] = -1 (t_5 = 0.55), so
  // y[5] = 0.25 + 0.1 = clipped 0.25 and y[6] = 0.15: it leaves the limit one sample after the
  // input turns, not after unwinding a stored excess.
  Diagram d("limit");
  d.Add<Step>("u", StepSettings{.time = 0.5, .before = 1, .after = -1});
  DiscreteIntegratorSettings s;
  s.upper = 0.25;
  d.Add<DiscreteIntegrator>("i", Sampled(s));
  d.Connect("u.y", "i.u");
  ExpectHeldSequence(std::move(d), "i.y", 0,
                     {0, 0.1, 0.2, 0.25, 0.25, 0.25, 0.15, 0.05, -0.05, -0.15}, 0);
}

TEST_P(DiscreteDiagram, IntegratorResetsOnARisingEdgeOrWhileTheLevelHolds) {
  // Forward Euler of u = 1 from x0 = 0, reset signal 0 -> 1 at t = 0.52 (between t_4 and t_5):
  // rising fires at t_5 only (y[5] = 0, then 0.1, 0.2, ...); level fires at every hit from t_5.
  for (const std::string trigger : {"rising", "level"}) {
    SCOPED_TRACE(trigger);
    Diagram d("reset");
    d.Add<Constant>("one", ConstantSettings{.value = {1}});
    d.Add<Step>("r", StepSettings{.time = 0.52, .before = 0, .after = 1});
    DiscreteIntegratorSettings s;
    s.reset = trigger;
    d.Add<DiscreteIntegrator>("i", Sampled(s));
    d.Connect("one.y", "i.u");
    d.Connect("r.y", "i.reset");
    std::vector<double> y{0, 0.1, 0.2, 0.3, 0.4};
    for (int k = 5; k < kHits; ++k) y.push_back(trigger == "rising" ? 0.1 * (k - 5) : 0);
    ExpectHeldSequence(std::move(d), "i.y", 0, y, 0);
  }
}

INSTANTIATE_TEST_SUITE_P(Solvers, DiscreteDiagram, ::testing::Values("rk4", "dopri5"));

TEST(DiscreteStateSpace, OutputIsHeldAndHasNoFeedthroughEvenWithD) {
  DiscreteTransferFunctionSettings s;
  s.numerator = {3};
  s.denominator = {1};
  const DiscreteTransferFunction gain(s);  // y[k] = 3 u[k], no state
  EXPECT_FALSE(gain.output_port(0).feedthrough.DependsOn(0));
  BlockHarness h(gain);
  h.SetChecked(true).SetInput(0, 2.0).SetDiscreteState(testing::Vec({7}));
  EXPECT_EQ(h.OutputValue(0), 7);  // the held y, not 3 u
  testing::ExpectVectorNear(h.DiscreteUpdate(), testing::Vec({6}));
}

TEST(DiscreteBlocks, RejectBadParameters) {
  using testing::ExpectParameterError;
  DiscreteTransferFunctionSettings tf;
  tf.denominator = {0, 1};
  ExpectParameterError([&] { DiscreteTransferFunction{tf}; }, "denominator",
                       "nonzero first coefficient");
  DiscreteFilterSettings filter;
  filter.numerator = {1};
  filter.width = 0;
  ExpectParameterError([&] { DiscreteFilter{filter}; }, "width", "at least 1");
  UnitDelaySettings delay;
  delay.period = 0;
  ExpectParameterError([&] { UnitDelay{delay}; }, "period", "must be positive");
  delay = {};
  delay.x0 = {1, 2};
  ExpectParameterError([&] { UnitDelay{delay}; }, "x0");
  DiscreteStateSpaceSettings ss;
  ss.A = {1, 0, 0};
  ss.B = {1};
  ss.C = {1};
  ExpectParameterError([&] { DiscreteStateSpace{ss}; }, "A", "n * n");
  DiscreteIntegratorSettings integrator;
  integrator.method = "euler";
  ExpectParameterError([&] { DiscreteIntegrator{integrator}; }, "method", "must be one of");
  integrator = {};
  integrator.lower = 1;
  integrator.upper = 0;
  ExpectParameterError([&] { DiscreteIntegrator{integrator}; }, "upper", "below lower");
  integrator = {};
  integrator.upper = -1;
  ExpectParameterError([&] { DiscreteIntegrator{integrator}; }, "x0", "within [lower, upper]");
  integrator = {};
  integrator.reset = "edge";
  ExpectParameterError([&] { DiscreteIntegrator{integrator}; }, "reset", "must be one of");
}

}  // namespace
}  // namespace blocksim
