// Pulse, Chirp, UniformNoise, Signal and FromFile against closed forms and hand-derived values,
// in the harness and in diagrams with a fixed-step and an adaptive solver.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "blocks/math/integrator.h"
#include "blocks/sources/chirp.h"
#include "blocks/sources/from_file.h"
#include "blocks/sources/pulse.h"
#include "blocks/sources/signal.h"
#include "blocks/sources/uniform_noise.h"
#include "core/block_harness.h"
#include "tests/blocks/block_test_util.h"
#include "tests/blocks/library/run_util.h"
#include "tests/support/scratch_dir.h"

namespace blocksim {
namespace {

using testing::ExpectParameterError;

class SourceRun : public SolverTest {};

TEST(Pulse, EdgesAreTimeEvents) {
  const Pulse pulse(PulseSettings{.period = 0.4, .duty = 0.25, .delay = 0.1});
  // Rising at 0.1, 0.5, 0.9, ...; falling 0.1 s later.
  EXPECT_DOUBLE_EQ(pulse.NextTimeEvent(0), 0.1);
  EXPECT_DOUBLE_EQ(pulse.NextTimeEvent(0.1), 0.2);
  EXPECT_DOUBLE_EQ(pulse.NextTimeEvent(0.3), 0.5);
  EXPECT_DOUBLE_EQ(pulse.NextTimeEvent(0.5), 0.6);
  BlockHarness h(pulse);
  EXPECT_EQ(h.SetTime(0.05).OutputValue(0), 0);
  EXPECT_EQ(h.SetTime(0.15).OutputValue(0), 1);
  EXPECT_EQ(h.SetTime(0.25).OutputValue(0), 0);
}

TEST_P(SourceRun, PulseTrainIntegratesToItsOnTime) {
  // Period 0.3, duty 0.4, amplitude 2, bias 0.5, first edge at 0.05: over [0, 1] the pulses are
  // on for 0.12 s from 0.05, 0.35, 0.65 and 0.95 (the last cut to 0.05 s): 0.41 s on. The
  // integral is 0.5 * 1 + 2 * 0.41 = 1.32, exact when steps land on the edges.
  Diagram d("pulse");
  d.Add<Pulse>(
      "p", PulseSettings{.amplitude = 2, .bias = 0.5, .period = 0.3, .duty = 0.4, .delay = 0.05});
  d.Add<Integrator>("x", IntegratorSettings{});
  d.Connect("p.y", "x.u");
  const auto result = Run(std::move(d), 1, {{"x.y", -1, "x"}});
  EXPECT_NEAR(testing::FinalValue(result.log, "x"), 1.32, 1e-12);
}

TEST(Chirp, FrequencySweepsLinearly) {
  const Chirp chirp(ChirpSettings{.amplitude = 2, .f0 = 1, .f1 = 3, .sweep_time = 4});
  // At t = 2: cycles = 1 * 2 + (3 - 1) * 4 / 8 = 3, a whole number: y = 0. At t = 0.25:
  // cycles = 0.25 + 2 * 0.0625 / 8 = 0.265625.
  BlockHarness h(chirp);
  EXPECT_NEAR(h.SetTime(2).OutputValue(0), 0, 1e-12);
  EXPECT_DOUBLE_EQ(h.SetTime(0.25).OutputValue(0), 2 * std::sin(2 * std::numbers::pi * 0.265625));
}

TEST(UniformNoise, DrawsStayInRangeWithTheMomentsOfAUniform) {
  // 20000 draws from U[-1, 3): mean 1, variance 16 / 12; tolerances about four standard errors.
  const double n = 20000;
  double sum = 0, sum_sq = 0;
  for (std::uint64_t k = 0; k < 20000; ++k) {
    const double w = UniformNoise::UnitDraw(7, k);
    ASSERT_GE(w, 0);
    ASSERT_LT(w, 1);
    const double y = -1 + 4 * w;
    sum += y;
    sum_sq += y * y;
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 1, 4 * std::sqrt(16.0 / 12 / n));
  EXPECT_NEAR(sum_sq / n - mean * mean, 16.0 / 12, 0.05);
}

TEST(UniformNoise, TheSameSeedGivesTheSameSequenceAndTheStateCounts) {
  EXPECT_EQ(UniformNoise::UnitDraw(3, 10), UniformNoise::UnitDraw(3, 10));
  EXPECT_NE(UniformNoise::UnitDraw(3, 10), UniformNoise::UnitDraw(4, 10));
  const UniformNoise noise(UniformNoiseSettings{.minimum = 2, .maximum = 4, .seed = 3});
  EXPECT_EQ(noise.discrete_initial_state()[0], 3);  // the middle before the first hit
  BlockHarness h(noise);
  h.SetDiscreteState(testing::Vec({0, 10}));
  const Eigen::VectorXd next = h.DiscreteUpdate();
  EXPECT_EQ(next[0], 2 + 2 * UniformNoise::UnitDraw(3, 10));
  EXPECT_EQ(next[1], 11);
}

TEST_P(SourceRun, SignalPiecewiseLinearAndHeldIntegrateExactly) {
  // times 0, 0.3, 1 and values 1, 2, 0. Linear: integral over [0, 1.2] is
  // 0.3 * 1.5 + 0.7 * 1 + 0.2 * 0 = 1.15. Held: 0.3 * 1 + 0.7 * 2 + 0 = 1.7.
  for (const char* method : {"linear", "hold"}) {
    SCOPED_TRACE(method);
    Diagram d("signal");
    d.Add<Signal>("s", SignalSettings{.times = {0, 0.3, 1}, .values = {1, 2, 0}, .method = method});
    d.Add<Integrator>("x", IntegratorSettings{});
    d.Connect("s.y", "x.u");
    const auto result = Run(std::move(d), 1.2, {{"x.y", -1, "x"}});
    EXPECT_NEAR(testing::FinalValue(result.log, "x"), method[0] == 'l' ? 1.15 : 1.7, 1e-12);
  }
}

TEST_P(SourceRun, FromFileReadsEveryColumnAfterTheTime) {
  // Two columns after the time: y1 = 2t rises 0 -> 4 over [0, 2]; y2 is 1 on [0, 1] and ramps
  // from 1 to -1 over [1, 2]. Their integrals over [0, 2]: 4, and 1 + 0 = 1.
  const auto path = (std::filesystem::temp_directory_path() / "blocksim_from_file.csv").string();
  std::ofstream(path) << "t, y1, y2\n0, 0, 1\n1, 2, 1\n2, 4, -1\n";
  Diagram d("file");
  d.Add<FromFile>("f", FromFileSettings{.file = path});
  d.Add<Integrator>("x", IntegratorSettings{.width = 2});
  d.Connect("f.y", "x.u");
  const auto result = Run(std::move(d), 2, {{"x.y", -1, "x"}});
  EXPECT_NEAR(result.log.value(result.log.rows() - 1, 0), 4, 1e-12);
  EXPECT_NEAR(result.log.value(result.log.rows() - 1, 1), 1, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Solvers, SourceRun, ::testing::Values("rk4", "dopri5"));

TEST(SourceBlocks, RejectBadParameters) {
  ExpectParameterError([] { Pulse(PulseSettings{.period = 0}); }, "period", "must be positive");
  ExpectParameterError([] { Pulse(PulseSettings{.duty = 1}); }, "duty", "between 0 and 1");
  ExpectParameterError([] { Chirp(ChirpSettings{.sweep_time = 0}); }, "sweep_time",
                       "must be positive");
  ExpectParameterError([] { UniformNoise(UniformNoiseSettings{.minimum = 1, .maximum = 0}); },
                       "maximum", "must be at least minimum");
  ExpectParameterError(
      [] {
        Signal(SignalSettings{.times = {0, 1}, .values = {1}});
      },
      "values", "needs 2 values (1 per time), got 1");
  ExpectParameterError(
      [] {
        Signal(SignalSettings{.times = {1, 0}, .values = {1, 2}});
      },
      "times", "must increase strictly");
  ExpectParameterError([] { FromFile(FromFileSettings{.file = "/nonexistent.csv"}); }, "file",
                       "cannot be opened");
}

TEST(FromFile, ATimeNotAfterTheOneBeforeIsNamedAtItsLine) {
  // The header is line 1 and a comment line 3, so the third data row, time 1 again, is line 5.
  const test_support::ScratchDir files;
  const std::string path = files.Write("series.csv", "t, y\n0, 1\n# held\n1, 2\n1, 3\n");
  ExpectParameterError([&] { FromFile(FromFileSettings{.file = path}); }, "file",
                       path + ":5: column 1: 1 must be above 1 (line 4)");
}

}  // namespace
}  // namespace blocksim
