#include <gtest/gtest.h>

#include <cmath>

#include "blocks/adrc/inlsef.h"
#include "blocks/adrc/nlsef.h"
#include "core/block_harness.h"
#include "tests/blocks/block_test_util.h"

namespace blocksim {
namespace {

using testing::ExpectParameterError;
using testing::Vec;

// u0 for the TD outputs (z1, z2) and the estimate xhat = (xhat1, xhat2, 100); the disturbance
// estimate 100 must not matter.
double Control(const StateErrorFeedback& sef, double z1, double z2, double xhat1, double xhat2) {
  BlockHarness h(sef);
  h.SetInput(StateErrorFeedback::kTracked, z1)
      .SetInput(StateErrorFeedback::kDerivative, z2)
      .SetInput(StateErrorFeedback::kEstimate, Vec({xhat1, xhat2, 100}));
  return h.OutputValue(StateErrorFeedback::kControl);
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

// mu e^2 = 4.9e6 overflows exp to inf; the gain must become k11, not NaN.
TEST(Inlsef, HugeErrorGivesTheLargeErrorGain) {
  const Inlsef sef(InlsefSettings{});
  const InlsefSettings d;
  EXPECT_NEAR(Control(sef, 1000, 0, 0, 0), d.k11 * std::pow(1000.0, d.alpha1), 1e-9);
}

TEST(Inlsef, DirectFeedthroughOfEveryInput) {
  const Inlsef sef(InlsefSettings{});
  for (int input = 0; input < 3; ++input) {
    EXPECT_TRUE(sef.output_port(0).feedthrough.DependsOn(input));
  }
  EXPECT_EQ(sef.input_port(StateErrorFeedback::kEstimate).width, 3);
}

TEST(Inlsef, ParameterErrors) {
  ExpectParameterError([] { Inlsef(InlsefSettings{.k11 = -1}); }, "k11");
  ExpectParameterError([] { Inlsef(InlsefSettings{.mu2 = -0.1}); }, "mu2");
  ExpectParameterError([] { Inlsef(InlsefSettings{.alpha1 = 0}); }, "alpha1");
  ExpectParameterError([] { Inlsef(Parameters{{"alpha2", -1.0}}); }, "alpha2");
}

// beta1 = 2, beta2 = 3, alpha1 = 0.5, alpha2 = 2, delta = 0.25.
TEST(Nlsef, HandWorkedControl) {
  const Nlsef sef(NlsefSettings{.beta1 = 2, .beta2 = 3, .alpha1 = 0.5, .alpha2 = 2, .delta = 0.25});
  // e1 = 4: fal = 2; e2 = 0.1 inside delta: fal = 0.1 / 0.25^(1 - 2) = 0.025.
  // u0 = 2 * 2 + 3 * 0.025 = 4.075.
  EXPECT_NEAR(Control(sef, 4, 0.1, 0, 0), 4.075, 1e-14);
  // e1 = 0, e2 = -0.5 outside delta: fal = -0.25, u0 = -0.75.
  EXPECT_NEAR(Control(sef, 0, 0, 0, 0.5), -0.75, 1e-14);
  ExpectParameterError([] { Nlsef(NlsefSettings{.delta = -1}); }, "delta");
  ExpectParameterError([] { Nlsef(NlsefSettings{.beta2 = -1}); }, "beta2");
}

}  // namespace
}  // namespace blocksim
