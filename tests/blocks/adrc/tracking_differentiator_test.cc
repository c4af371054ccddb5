#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "blocks/adrc/fhan_td.h"
#include "blocks/adrc/linear_td.h"
#include "blocks/adrc/sond.h"
#include "core/block_harness.h"
#include "tests/blocks/block_test_util.h"

namespace blocksim {
namespace {

using testing::ExpectParameterError;
using testing::Vec;
using testing::VectorNear;

// The derivative of the TD's state (z1, z2) at reference r.
Eigen::VectorXd Rate(const TrackingDifferentiator& td, double r, double z1, double z2) {
  BlockHarness h(td);
  h.SetInput(TrackingDifferentiator::kReference, r).SetContinuousState(Vec({z1, z2}));
  return h.Derivatives();
}

TEST(TrackingDifferentiator, OutputsAreTheStateWithoutFeedthrough) {
  const Sond sond(SondSettings{});
  BlockHarness h(sond);
  h.SetInput(0, 7.0).SetContinuousState(Vec({0.25, -3}));
  EXPECT_EQ(h.OutputValue(TrackingDifferentiator::kTracked), 0.25);
  EXPECT_EQ(h.OutputValue(TrackingDifferentiator::kDerivative), -3);
  for (int port = 0; port < sond.num_outputs(); ++port) {
    EXPECT_FALSE(sond.output_port(port).feedthrough.DependsOn(0));
  }
  EXPECT_EQ(sond.num_zero_crossings(), 0);
}

TEST(TrackingDifferentiator, InitialStateFromZ0) {
  const LinearTd td(LinearTdSettings{.z0 = {1.5, -2}});
  EXPECT_TRUE(VectorNear(td.continuous_initial_state(), Vec({1.5, -2}), 0));
}

// a = 0.5, b = 2, c = 4, sigma = 3. With the error e = z1 - r = 2 ln 2, b e / c = ln 2 and
// tanh(ln 2) = (2 - 1/2) / (2 + 1/2) = 0.6, so with z2 = 1:
//   z2' = -9 [0.5 * 0.6 + 0.5 * 2 ln 2] - 3 * 1 = -5.7 - 9 ln 2.
TEST(Sond, HandWorkedAcceleration) {
  const Sond sond(SondSettings{.a = 0.5, .b = 2, .c = 4, .sigma = 3});
  const double e = 2 * std::log(2.0);
  EXPECT_TRUE(VectorNear(Rate(sond, 1, 1 + e, 1), Vec({1, -5.7 - 9 * std::log(2.0)}), 1e-12));
  // Negative error, z2 = 0: z2' = -9 [-0.3 - ln 2] = 2.7 + 9 ln 2.
  EXPECT_TRUE(VectorNear(Rate(sond, 1, 1 - e, 0), Vec({0, 2.7 + 9 * std::log(2.0)}), 1e-12));
  // At rest on the reference nothing moves: no offset.
  EXPECT_TRUE(VectorNear(Rate(sond, 1, 1, 0), Vec({0, 0}), 0));
}

// The bracket is a tanh(b e / c) + (1 - a) e; with a = 0 Sond is the linear TD with zeta = 0.5.
TEST(Sond, LinearLimitIsLinearTd) {
  const Sond sond(SondSettings{.a = 0, .sigma = 26.5});
  const LinearTd linear(LinearTdSettings{.sigma = 26.5, .zeta = 0.5});
  std::mt19937 random(3);
  std::uniform_real_distribution<double> value(-5, 5);
  for (int k = 0; k < 100; ++k) {
    const double r = value(random), z1 = value(random), z2 = value(random);
    EXPECT_TRUE(VectorNear(Rate(sond, r, z1, z2), Rate(linear, r, z1, z2), 1e-9));
  }
}

TEST(Sond, ParameterErrors) {
  ExpectParameterError([] { Sond(SondSettings{.a = 1.5}); }, "a");
  ExpectParameterError([] { Sond(SondSettings{.b = 0}); }, "b");
  ExpectParameterError([] { Sond(SondSettings{.c = -1}); }, "c");
  ExpectParameterError([] { Sond(SondSettings{.sigma = 0}); }, "sigma");
  ExpectParameterError([] { Sond(SondSettings{.z0 = {1}}); }, "z0");
  ExpectParameterError([] { Sond(Parameters{{"sigma", std::string("fast")}}); }, "sigma");
  ExpectParameterError([] { Sond(Parameters{{"gain", 2.0}}); }, "gain");
}

// sigma = 2, zeta = 0.75: z2' = -4 e - 3 z2.
TEST(LinearTd, HandWorkedAcceleration) {
  const LinearTd td(LinearTdSettings{.sigma = 2, .zeta = 0.75});
  EXPECT_TRUE(VectorNear(Rate(td, 0.5, 1, 1), Vec({1, -4 * 0.5 - 3}), 1e-15));
  EXPECT_TRUE(VectorNear(Rate(td, 1, 0.5, -1), Vec({-1, 4 * 0.5 + 3}), 1e-15));
  ExpectParameterError([] { LinearTd(LinearTdSettings{.zeta = 0}); }, "zeta");
}

// r0 = 2, h0 = 0.5: the state relative to the reference is (2.3, -1.6), where fhan = -0.8
// (worked out in fal_test.cc).
TEST(FhanTd, AccelerationIsFhanOfTheError) {
  const FhanTd td(FhanTdSettings{.r0 = 2, .h0 = 0.5});
  EXPECT_TRUE(VectorNear(Rate(td, 1, 3.3, -1.6), Vec({-1.6, -0.8}), 1e-12));
  EXPECT_TRUE(VectorNear(Rate(td, -1, -4, 0), Vec({0, 2}), 1e-12));
  ExpectParameterError([] { FhanTd(FhanTdSettings{.r0 = -1}); }, "r0");
  ExpectParameterError([] { FhanTd(FhanTdSettings{.h0 = 0}); }, "h0");
}

TEST(TrackingDifferentiators, ParametersPathMatchesTypedPath) {
  const Sond typed(SondSettings{});
  const Sond from_parameters(Parameters{});
  const FhanTd fhan(Parameters{{"r0", 2.0}, {"h0", 0.5}});
  EXPECT_TRUE(VectorNear(Rate(typed, 1, 0.3, 2), Rate(from_parameters, 1, 0.3, 2), 0));
  EXPECT_TRUE(VectorNear(Rate(fhan, 1, 3.3, -1.6), Vec({-1.6, -0.8}), 1e-12));
}

}  // namespace
}  // namespace blocksim
