#include "blocks/math/transport_delay.h"

#include <gtest/gtest.h>

#include <cmath>

#include "blocks/sources/sine.h"
#include "core/block_harness.h"
#include "tests/blocks/block_test_util.h"
#include "tests/blocks/library/run_util.h"

namespace blocksim {
namespace {

using testing::ExpectParameterError;

class DelayRun : public SolverTest {};

TEST_P(DelayRun, SineDelayedIsTheShiftedSine) {
  // y = initial (-0.5) for t < 0.75, then sin(3 (t - 0.75)). Interpolating the history linearly
  // between major steps of at most 0.01 s misses by at most h^2/8 |u''| = 1e-4 * 9 / 8.
  Diagram d("delay");
  d.Add<Sine>("u", SineSettings{.frequency = 3});
  d.Add<TransportDelay>("d", TransportDelaySettings{.delay = 0.75, .initial = -0.5});
  d.Connect("u.y", "d.u");
  const auto result = Run(std::move(d), 5, {{"d.y", -1, "y"}});
  size_t checked = 0;
  for (size_t row = 0; row < result.log.rows(); ++row) {
    const double t = result.log.times()[row];
    const double expected = t < 0.75 ? -0.5 : std::sin(3 * (t - 0.75));
    EXPECT_NEAR(result.log.value(row, 0), expected, 1.2e-4) << "t = " << t;
    ++checked;
  }
  EXPECT_GT(checked, 400u);
  EXPECT_EQ(result.stats.events, 1);  // the start of the delayed input, located
}

TEST_P(DelayRun, AVaryingDelayFromItsInputShiftsTheSineByIt) {
  // u = sin(3t) delayed by d(t) = 0.5 + 0.25 sin(2t) (bounded by max_delay = 1): y = -0.5 until
  // t - d(t) reaches 0 (at t* = 0.5 + 0.25 sin(2 t*), 0.7494), then sin(3 (t - d(t))); g = t - d(t)
  // rises throughout (its slope 1 - 0.5 cos(2t) > 0), so the switch is one located event.
  // The history is interpolated as for a fixed delay: at most h^2/8 |u''| off, 9/8 * 1e-4.
  Diagram d("variable_delay");
  d.Add<Sine>("u", SineSettings{.frequency = 3});
  d.Add<Sine>("delay", SineSettings{.amplitude = 0.25, .frequency = 2, .bias = 0.5});
  d.Add<TransportDelay>(
      "d", TransportDelaySettings{.initial = -0.5, .max_delay = 1, .delay_from = "input"});
  d.Connect("u.y", "d.u");
  d.Connect("delay.y", "d.d");
  const auto result = Run(std::move(d), 5, {{"d.y", -1, "y"}});
  size_t checked = 0;
  for (size_t row = 0; row < result.log.rows(); ++row) {
    const double t = result.log.times()[row];
    const double past = t - (0.5 + 0.25 * std::sin(2 * t));
    if (std::abs(past) < 1e-9) continue;  // the switch itself
    const double expected = past < 0 ? -0.5 : std::sin(3 * past);
    EXPECT_NEAR(result.log.value(row, 0), expected, 1.2e-4) << "t = " << t;
    ++checked;
  }
  EXPECT_GT(checked, 400u);
  EXPECT_EQ(result.stats.events, 1);  // the start of the delayed input, located
}

INSTANTIATE_TEST_SUITE_P(Solvers, DelayRun, ::testing::Values("rk4", "dopri5"));

TEST(TransportDelay, InterpolatesItsHistoryAndDropsWhatIsTooOld) {
  const TransportDelay delay(TransportDelaySettings{.delay = 1, .max_delay = 2});
  BlockHarness h(delay);
  // Major steps at t = 0, 1, 3 with u = 0, 10, 30.
  for (const auto& [t, u] : {std::pair{0.0, 0.0}, {1.0, 10.0}, {3.0, 30.0}}) {
    h.SetTime(t).SetInput(0, u).AdvanceMajorStep();
  }
  h.SetMode(0, 1);
  EXPECT_EQ(h.SetTime(3.5).OutputValue(0), 25);  // u(2.5) between (1, 10) and (3, 30)
  EXPECT_EQ(h.SetTime(2).OutputValue(0), 10);
  EXPECT_EQ(h.SetTime(4.5).OutputValue(0), 30);  // past the history: the last value
  h.SetMode(0, -1);
  EXPECT_EQ(h.SetTime(0.5).OutputValue(0), 0);  // before the start has come through: initial
}

TEST(TransportDelay, ADelayFromItsInputIsClippedToZeroAndMaxDelay) {
  const TransportDelay delay(TransportDelaySettings{.max_delay = 2, .delay_from = "input"});
  EXPECT_TRUE(delay.output_port(0).feedthrough.DependsOn(delay.FindInput("d")));
  EXPECT_FALSE(delay.output_port(0).feedthrough.DependsOn(delay.FindInput("u")));
  BlockHarness h(delay);
  // Major steps at t = 0, 1, 2, 3 with u = 0, 10, 20, 30.
  for (double t : {0.0, 1.0, 2.0, 3.0}) h.SetTime(t).SetInput("u", 10 * t).AdvanceMajorStep();
  h.SetMode(0, 1).SetTime(3);
  EXPECT_EQ(h.SetInput("d", 0.5).OutputValue(0), 25);           // u(2.5)
  EXPECT_EQ(h.SetInput("d", 5.0).OutputValue(0), 10);           // clipped to 2: u(1)
  EXPECT_EQ(h.SetInput("d", -1.0).OutputValue(0), 30);          // clipped to 0: u(3)
  EXPECT_EQ(h.SetInput("d", 0.5).ZeroCrossings()[0], 3 - 0.5);  // t - start - delay
}

TEST(TransportDelay, RejectsBadDelays) {
  ExpectParameterError([] { TransportDelay(TransportDelaySettings{.delay = 0}); }, "delay",
                       "must be positive");
  ExpectParameterError([] { TransportDelay(TransportDelaySettings{.delay = 2, .max_delay = 1}); },
                       "max_delay", "must be at least delay");
  ExpectParameterError([] { TransportDelay(TransportDelaySettings{.delay_from = "signal"}); },
                       "delay_from", "must be one of");
}

}  // namespace
}  // namespace blocksim
