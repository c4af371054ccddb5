#include "blocks/sources/sine.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "blocks/standard_blocks.h"
#include "core/block_harness.h"
#include "tests/blocks/block_test_util.h"

namespace blocksim {
namespace {

using testing::ExpectParameterError;

constexpr double kPi = std::numbers::pi;

TEST(Sine, AmplitudeFrequencyPhaseAndBias) {
  // 2 sin(3 t) + 1 peaks at 3 t = pi/2, i.e. t = pi/6, with 2 + 1 = 3, and is at the bias 1 at
  // t = pi/3.
  const Sine sine(SineSettings{.amplitude = 2, .frequency = 3, .phase = 0, .bias = 1});
  BlockHarness h(sine);
  EXPECT_NEAR(h.SetTime(kPi / 6).OutputValue(0), 3, 1e-15);
  EXPECT_NEAR(h.SetTime(kPi / 3).OutputValue(0), 1, 1e-15);
  // A phase of pi/2 makes it a cosine: sin(pi/2) = 1 at t = 0.
  EXPECT_NEAR(BlockHarness(Sine(SineSettings{.phase = kPi / 2})).SetTime(0).OutputValue(0), 1,
              1e-15);
}

TEST(Sine, FrequencyIsAngular) {
  // frequency = 2 pi rad/s is 1 Hz: back to the start after 1 s, at the trough after 0.75 s.
  const auto sine = StandardBlocks().Make(
      "Sine", {{"amplitude", 1.0}, {"frequency", 2 * kPi}, {"phase", 0.0}, {"bias", 0.0}});
  BlockHarness h(*sine);
  EXPECT_NEAR(h.SetTime(1).OutputValue(0), 0, 1e-14);
  EXPECT_NEAR(h.SetTime(0.75).OutputValue(0), -1, 1e-14);
}

TEST(Sine, RejectsValuesThatAreNotFinite) {
  ExpectParameterError([] { Sine(SineSettings{.amplitude = NAN}); }, "amplitude",
                       "must be finite, got nan");
  ExpectParameterError([] { Sine(SineSettings{.frequency = INFINITY}); }, "frequency",
                       "must be finite, got inf");
  ExpectParameterError([] { Sine(SineSettings{.phase = -INFINITY}); }, "phase",
                       "must be finite, got -inf");
  ExpectParameterError(
      [] {
        StandardBlocks().Make("Sine", {{"bias", NAN}});
      },
      "bias", "must be finite, got nan");
}

}  // namespace
}  // namespace blocksim
