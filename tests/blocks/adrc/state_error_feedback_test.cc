#include <gtest/gtest.h>

#include <cmath>

#include "blocks/adrc/inlsef.h"
#include "blocks/adrc/nlsef.h"
#include "blocks/standard_blocks.h"
#include "core/block_harness.h"
#include "tests/blocks/block_test_util.h"

namespace blocksim {
namespace {

using testing::ExampleWith;
using testing::ExpectParameterError;
using testing::Vec;

// u0 for the TD outputs (z1, z2) and the estimate xhat = (xhat1, xhat2, 100); the disturbance
// estimate 100 must not matter.
double Control(const StateErrorFeedback& sef, double z1, double z2, double xhat1, double xhat2) {
  BlockHarness h(sef);
  h.SetInput("z1", z1).SetInput("z2", z2).SetInput("xhat", Vec({xhat1, xhat2, 100}));
  return h.OutputValue("u0");
}

// k11 = 2, k12 = 4, mu1 = ln 3, alpha1 = 0.5; k21 = 1, k22 = 2, mu2 = 0, alpha2 = 1.
// For e1 = 1: exp(mu1) = 3, k1 = 2 + 4 / 4 = 3, term 3 * 1^0.5 = 3.
// mu2 = 0 makes k2 = 1 + 2 / 2 = 2 for every e2, term 2 e2.
InlsefSettings HandSettings() {
  return {.k11 = 2,
          .k12 = 4,
          .k21 = 1,
          .k22 = 2,
          .mu1 = std::log(3.0),
          .mu2 = 0,
          .alpha1 = 0.5,
          .alpha2 = 1};
}

TEST(Inlsef, HandWorkedControl) {
  const Inlsef sef(HandSettings());
  // e1 = z1 - xhat1 = 1.5 - 0.5 = 1, e2 = z2 - xhat2 = 0 - 0.5 = -0.5: u0 = 3 + 2 (-0.5) = 2.
  EXPECT_NEAR(Control(sef, 1.5, 0, 0.5, 0.5), 2, 1e-14);
  // e1 = -1, e2 = 0: u0 = -3 (odd in e1; sgn(0) kills the e2 term).
  EXPECT_NEAR(Control(sef, 0, 0.5, 1, 0.5), -3, 1e-14);
  // e1 = 0, e2 = 0.25: u0 = 0.5.
  EXPECT_NEAR(Control(sef, 1, 0.75, 1, 0.5), 0.5, 1e-14);
  EXPECT_EQ(Control(sef, 1, 0.5, 1, 0.5), 0);
}

// For e1 = 4: |4|^0.5 = 2 and k1 = 2 + 4 / (1 + 3^16): the extra gain has all but vanished.
TEST(Inlsef, GainFallsWithTheError) {
  const Inlsef sef(HandSettings());
  EXPECT_NEAR(Control(sef, 4, 0, 0, 0), 2 * (2 + 4 / (1 + std::pow(3.0, 16))), 1e-14);
}

// The paper's set for EADRC-NLESO (Section 6).
InlsefSettings PaperSettings() {
  return {.k11 = 1.95599,
          .k12 = 1.22208,
          .k21 = 0.50231,
          .k22 = 3.2652,
          .mu1 = 4.92537,
          .mu2 = 3.74434,
          .alpha1 = 0.693947,
          .alpha2 = 0.770208};
}

// mu e^2 = 4.9e6 overflows exp to inf; the gain must become k11, not NaN.
TEST(Inlsef, HugeErrorGivesTheLargeErrorGain) {
  const InlsefSettings s = PaperSettings();
  const Inlsef sef(s);
  EXPECT_NEAR(Control(sef, 1000, 0, 0, 0), s.k11 * std::pow(1000.0, s.alpha1), 1e-9);
}

TEST(Inlsef, DirectFeedthroughOfEveryInput) {
  const Inlsef sef(PaperSettings());
  for (int input = 0; input < 3; ++input) {
    EXPECT_TRUE(sef.output_port(0).feedthrough.DependsOn(input));
  }
  EXPECT_EQ(sef.input_port(sef.FindInput("xhat")).width, 3);
}

TEST(Inlsef, ParameterErrors) {
  InlsefSettings s = HandSettings();
  s.k11 = -1;
  ExpectParameterError([&] { Inlsef{s}; }, "k11", "must be non-negative");
  s = HandSettings();
  s.mu2 = -0.1;
  ExpectParameterError([&] { Inlsef{s}; }, "mu2", "must be non-negative");
  s = HandSettings();
  s.alpha1 = 0;
  ExpectParameterError([&] { Inlsef{s}; }, "alpha1", "must be positive");
  ExpectParameterError(
      [] { StandardBlocks().Make("Inlsef", ExampleWith("Inlsef", "alpha2", -1.0)); }, "alpha2",
      "must be positive");
}

// The paper tunes the gains per observer: none has a neutral value.
TEST(Inlsef, GainsAreRequired) {
  ExpectParameterError([] { Inlsef(InlsefSettings{}); }, "k11", "of Inlsef is required");
  InlsefSettings s = HandSettings();
  s.alpha2 = NAN;
  ExpectParameterError([&] { Inlsef{s}; }, "alpha2", "of Inlsef is required");
}

// beta1 = 2, beta2 = 3, alpha1 = 0.5, alpha2 = 2, delta = 0.25.
TEST(Nlsef, HandWorkedControl) {
  const Nlsef sef(NlsefSettings{.beta1 = 2, .beta2 = 3, .alpha1 = 0.5, .alpha2 = 2, .delta = 0.25});
  // e1 = 4: fal = 2; e2 = 0.1 inside delta: fal = 0.1 / 0.25^(1 - 2) = 0.025.
  // u0 = 2 * 2 + 3 * 0.025 = 4.075.
  EXPECT_NEAR(Control(sef, 4, 0.1, 0, 0), 4.075, 1e-14);
  // e1 = 0, e2 = -0.5 outside delta: fal = -0.25, u0 = -0.75.
  EXPECT_NEAR(Control(sef, 0, 0, 0, 0.5), -0.75, 1e-14);
}

TEST(Nlsef, ParameterErrors) {
  const NlsefSettings valid{.beta1 = 2, .beta2 = 3, .alpha1 = 0.5, .alpha2 = 2, .delta = 0.25};
  NlsefSettings s = valid;
  s.delta = -1;
  ExpectParameterError([&] { Nlsef{s}; }, "delta", "must be non-negative");
  s = valid;
  s.beta2 = -1;
  ExpectParameterError([&] { Nlsef{s}; }, "beta2", "must be non-negative");
  s = valid;
  s.delta = NAN;
  ExpectParameterError([&] { Nlsef{s}; }, "delta", "of Nlsef is required");
  ExpectParameterError([] { Nlsef(NlsefSettings{}); }, "beta1", "of Nlsef is required");
}

}  // namespace
}  // namespace blocksim
