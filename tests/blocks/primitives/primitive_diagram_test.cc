// Primitives in whole diagrams, run by the simulator and checked against analytic results: the
// block contract (modes, time events, sample hits) as the engine exercises it. Each runs with a
// fixed-step and an adaptive solver.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "blocks/discrete/zero_order_hold.h"
#include "blocks/math/demux.h"
#include "blocks/math/gain.h"
#include "blocks/math/integrator.h"
#include "blocks/math/mux.h"
#include "blocks/math/transfer_function.h"
#include "blocks/nonlinear/saturation.h"
#include "blocks/sources/clock.h"
#include "blocks/sources/constant.h"
#include "blocks/sources/gaussian_noise.h"
#include "blocks/sources/ramp.h"
#include "blocks/sources/sine.h"
#include "blocks/sources/step.h"
#include "tests/core/diagram_runner.h"

namespace blocksim {
namespace {

using testing::FinalValue;
using testing::RunDiagram;

class PrimitiveDiagram : public ::testing::TestWithParam<std::string> {
 protected:
  // rk4 with `fixed_step`, or dopri5 at tight tolerances; the fixed steps below do not divide the
  // switch times and sample periods, so only the engine's events put major steps on them.
  SimulatorConfig Settings(double stop, double fixed_step) const {
    SimulatorConfig config;
    config.solver = GetParam();
    config.stop = stop;
    config.step = IsFixedStep(config.solver) ? fixed_step : 1e-3;
    config.rtol = 1e-10;
    config.atol = 1e-12;
    return config;
  }
};

// The value of `column` at the logged time nearest `time`, which must be logged to 1e-12.
double ValueAt(const SignalLog& log, const std::string& column, double time) {
  for (size_t row = 0; row < log.rows(); ++row) {
    if (std::abs(log.times()[row] - time) < 1e-12) return log.value(row, log.FindColumn(column));
  }
  ADD_FAILURE() << "no logged row at t = " << time;
  return NAN;
}

TEST_P(PrimitiveDiagram, StepThroughIntegratorIsARampFromTheSwitch) {
  // x' = 2 for t >= 0.35, 0 before: x = 2 (t - 0.35) after the switch, exact for both solvers
  // when no step straddles it. x(1) = 2 * 0.65 = 1.3.
  Diagram d("ramp");
  d.Add<Step>("step", StepSettings{.time = 0.35, .before = 0, .after = 2});
  d.Add<Integrator>("x", IntegratorSettings{});
  d.Connect("step.y", "x.u");
  const auto result = RunDiagram(std::move(d), Settings(1, 0.03), {{"x.y", -1, "x"}});
  EXPECT_EQ(ValueAt(result.log, "x", 0.35), 0);  // a major step landed on the switch
  for (size_t row = 0; row < result.log.rows(); ++row) {
    const double t = result.log.times()[row];
    EXPECT_NEAR(result.log.value(row, 0), 2 * std::max(0.0, t - 0.35), 1e-12) << "t = " << t;
  }
  EXPECT_NEAR(FinalValue(result.log, "x"), 1.3, 1e-12);
}

TEST_P(PrimitiveDiagram, IntegralOfARampIsAParabolaFromItsStart) {
  // Ramp from 1 with slope 4 after t = 0.25: its integral at t = 1 is
  // 1 * 1 + 4 * 0.75^2 / 2 = 2.125; both solvers integrate the pieces exactly.
  Diagram d("parabola");
  d.Add<Ramp>("ramp", RampSettings{.start = 0.25, .slope = 4, .initial = 1});
  d.Add<Integrator>("x", IntegratorSettings{});
  d.Connect("ramp.y", "x.u");
  const auto result = RunDiagram(std::move(d), Settings(1, 0.03), {{"x.y", -1, "x"}});
  EXPECT_NEAR(ValueAt(result.log, "x", 0.25), 0.25, 1e-12);
  EXPECT_NEAR(FinalValue(result.log, "x"), 2.125, 1e-12);
}

TEST_P(PrimitiveDiagram, FirstOrderLagStepResponse) {
  // 1 / (s + 1) driven by a unit step at t = 0.5: y = 1 - exp(-(t - 0.5)) from the step on.
  Diagram d("lag");
  d.Add<Step>("step", StepSettings{.time = 0.5, .before = 0, .after = 1});
  d.Add<TransferFunction>("g", TransferFunctionSettings{.numerator = {1}, .denominator = {1, 1}});
  d.Connect("step.y", "g.u");
  const auto result = RunDiagram(std::move(d), Settings(5, 1e-3), {{"g.y", -1, "y"}});
  ASSERT_GT(result.log.rows(), 10u);
  for (size_t row = 0; row < result.log.rows(); ++row) {
    const double t = result.log.times()[row];
    const double expected = t < 0.5 ? 0 : 1 - std::exp(-(t - 0.5));
    EXPECT_NEAR(result.log.value(row, 0), expected, 1e-9) << "t = " << t;
  }
}

TEST_P(PrimitiveDiagram, SecondOrderStepResponse) {
  // 1 / ((s + 1)(s + 2)) = 1 / (s^2 + 3 s + 2) with a unit step at 0: by partial fractions of
  // 1 / (s (s + 1) (s + 2)), y = 1/2 - exp(-t) + exp(-2 t) / 2.
  Diagram d("second_order");
  d.Add<Constant>("one", ConstantSettings{.value = {1}});
  d.Add<TransferFunction>("g",
                          TransferFunctionSettings{.numerator = {1}, .denominator = {1, 3, 2}});
  d.Connect("one.y", "g.u");
  const auto result = RunDiagram(std::move(d), Settings(4, 1e-3), {{"g.y", -1, "y"}});
  for (size_t row = 0; row < result.log.rows(); ++row) {
    const double t = result.log.times()[row];
    EXPECT_NEAR(result.log.value(row, 0), 0.5 - std::exp(-t) + 0.5 * std::exp(-2 * t), 1e-9)
        << "t = " << t;
  }
}

TEST_P(PrimitiveDiagram, ZeroOrderHoldSamplesExactlyAtItsHits) {
  // The clock sampled every 0.1 s: at each hit t_k = k * 0.1 the held value is t_k itself, and in
  // between it stays at the last hit's time.
  Diagram d("hold");
  d.Add<Clock>("clock");
  d.Add<ZeroOrderHold>("zoh", ZeroOrderHoldSettings{.period = 0.1});
  d.Connect("clock.y", "zoh.u");
  const auto result = RunDiagram(std::move(d), Settings(1, 0.03), {{"zoh.y", -1, "held"}});
  for (int k = 0; k <= 10; ++k) {
    EXPECT_NEAR(ValueAt(result.log, "held", k * 0.1), k * 0.1, 1e-12) << "hit " << k;
  }
  for (size_t row = 0; row < result.log.rows(); ++row) {
    const double t = result.log.times()[row];
    const double last_hit = std::floor(t / 0.1 + 1e-9) * 0.1;
    EXPECT_NEAR(result.log.value(row, 0), last_hit, 1e-12) << "t = " << t;
  }
}

TEST_P(PrimitiveDiagram, NoiseIsHeldBetweenHitsAndIndependentOfTheSolver) {
  // Whatever steps the solver takes, the value logged at t is draw k = floor(t / 0.01) of seed 3:
  // 0.5 + 2 z_k. The integrator gives the solvers a state to step.
  Diagram d("noise");
  d.Add<GaussianNoise>(
      "noise", GaussianNoiseSettings{.mean = 0.5, .variance = 4, .seed = 3, .period = 0.01});
  d.Add<Integrator>("x", IntegratorSettings{});
  d.Connect("noise.y", "x.u");
  const auto result = RunDiagram(std::move(d), Settings(0.5, 0.003), {{"noise.y", -1, "n"}});
  ASSERT_GT(result.log.rows(), 50u);
  for (size_t row = 0; row < result.log.rows(); ++row) {
    const double t = result.log.times()[row];
    const auto k = static_cast<std::uint64_t>(std::floor(t / 0.01 + 1e-9));
    EXPECT_EQ(result.log.value(row, 0), 0.5 + 2 * GaussianNoise::StandardNormal(3, k))
        << "t = " << t;
  }
}

TEST_P(PrimitiveDiagram, SaturatedSineIntegratesAcrossLocatedEdges) {
  // sat(2 sin t) on [0, pi] is clipped at 1 on (pi/6, 5 pi/6), where 2 sin t > 1, so its integral
  // is 2 * int_0^(pi/6) 2 sin t dt + (2 pi / 3) * 1 = 4 (1 - cos(pi/6)) + 2 pi / 3
  // = 4 - 2 sqrt(3) + 2 pi / 3.
  constexpr double kPi = std::numbers::pi;
  Diagram d("clipped");
  d.Add<Sine>("sine", SineSettings{.amplitude = 2, .frequency = 1});
  d.Add<Saturation>("limit", SaturationSettings{.lower = -1, .upper = 1});
  d.Add<Integrator>("x", IntegratorSettings{});
  d.Connect("sine.y", "limit.u");
  d.Connect("limit.y", "x.u");
  const auto result = RunDiagram(std::move(d), Settings(kPi, 1e-3), {{"x.y", -1, "x"}});
  EXPECT_NEAR(FinalValue(result.log, "x"), 4 - 2 * std::sqrt(3.0) + 2 * kPi / 3, 1e-8);
  EXPECT_GE(result.stats.events, 2);  // entering and leaving the clipped arc
}

TEST_P(PrimitiveDiagram, VectorSignalsThroughMuxGainAndDemux) {
  // [1, 2] and t stacked, doubled and split again: y1 = 2, y2 = [4, 2 t].
  Diagram d("vectors");
  d.Add<Constant>("c", ConstantSettings{.value = {1, 2}});
  d.Add<Clock>("clock");
  d.Add<Mux>("mux", MuxSettings{.widths = {2, 1}});
  d.Add<Gain>("gain", GainSettings{.k = 2, .width = 3});
  d.Add<Demux>("demux", DemuxSettings{.widths = {1, 2}});
  d.Connect("c.y", "mux.u1");
  d.Connect("clock.y", "mux.u2");
  d.Connect("mux.y", "gain.u");
  d.Connect("gain.y", "demux.u");
  const auto result =
      RunDiagram(std::move(d), Settings(0.5, 0.1), {{"demux.y1", -1, "a"}, {"demux.y2", -1, "b"}});
  EXPECT_EQ(FinalValue(result.log, "a"), 2);
  EXPECT_EQ(FinalValue(result.log, "b[0]"), 4);
  EXPECT_NEAR(FinalValue(result.log, "b[1]"), 1.0, 1e-12);  // 2 * 0.5
}

INSTANTIATE_TEST_SUITE_P(Solvers, PrimitiveDiagram, ::testing::Values("rk4", "dopri5"));

}  // namespace
}  // namespace blocksim
