#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "blocks/adrc/fhan_td.h"
#include "blocks/adrc/linear_td.h"
#include "blocks/adrc/sond.h"
#include "blocks/standard_blocks.h"
#include "core/block_harness.h"
#include "tests/blocks/block_test_util.h"

namespace blocksim {
namespace {

using testing::ExampleWith;
using testing::ExpectParameterError;
using testing::Vec;
using testing::VectorNear;

// The derivative of the TD's state (z1, z2) at reference r.
Eigen::VectorXd Rate(const TrackingDifferentiator& td, double r, double z1, double z2) {
  BlockHarness h(td);
  h.SetInput("r", r).SetContinuousState(Vec({z1, z2}));
  return h.Derivatives();
}

// The paper's SOND (Section 6).
SondSettings PaperSond() { return {.a = 0.97893, .b = 5.58718, .c = 8.38639, .sigma = 26.5}; }

TEST(TrackingDifferentiator, OutputsAreTheStateWithoutFeedthrough) {
  const Sond sond(PaperSond());
  BlockHarness h(sond);
  h.SetInput("r", 7.0).SetContinuousState(Vec({0.25, -3}));
  EXPECT_EQ(h.OutputValue("z1"), 0.25);
  EXPECT_EQ(h.OutputValue("z2"), -3);
  for (int port = 0; port < sond.num_outputs(); ++port) {
    EXPECT_FALSE(sond.output_port(port).feedthrough.DependsOn(0));
  }
  EXPECT_EQ(sond.num_zero_crossings(), 0);
}

TEST(TrackingDifferentiator, InitialStateFromZ0) {
  const LinearTd td(LinearTdSettings{.sigma = 2, .zeta = 1, .z0 = {1.5, -2}});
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
  const Sond sond(SondSettings{.a = 0, .b = 1, .c = 1, .sigma = 26.5});
  const LinearTd linear(LinearTdSettings{.sigma = 26.5, .zeta = 0.5});
  std::mt19937 random(3);
  std::uniform_real_distribution<double> value(-5, 5);
  for (int k = 0; k < 100; ++k) {
    const double r = value(random), z1 = value(random), z2 = value(random);
    EXPECT_TRUE(VectorNear(Rate(sond, r, z1, z2), Rate(linear, r, z1, z2), 1e-9));
  }
}

TEST(Sond, ParameterErrors) {
  SondSettings s = PaperSond();
  s.a = 1.5;
  ExpectParameterError([&] { Sond{s}; }, "a", "must be from 0 to 1");
  s = PaperSond();
  s.b = 0;
  ExpectParameterError([&] { Sond{s}; }, "b", "must be positive");
  s = PaperSond();
  s.c = -1;
  ExpectParameterError([&] { Sond{s}; }, "c", "must be positive");
  s = PaperSond();
  s.sigma = 0;
  ExpectParameterError([&] { Sond{s}; }, "sigma", "must be positive");
  s = PaperSond();
  s.z0 = {1};
  ExpectParameterError([&] { Sond{s}; }, "z0", "needs 2 values");
  s = PaperSond();
  s.z0 = {0, NAN};
  ExpectParameterError([&] { Sond{s}; }, "z0", "must be finite in every element");
  ExpectParameterError(
      [] { StandardBlocks().Make("Sond", ExampleWith("Sond", "sigma", std::string("fast"))); },
      "sigma", "must be a number");
  ExpectParameterError([] { StandardBlocks().Make("Sond", ExampleWith("Sond", "gain", 2.0)); },
                       "gain", "has no parameter");
}

// The reconstruction has no neutral shape: a, b, c and sigma are the paper's or the user's.
TEST(Sond, ParametersAreRequired) {
  ExpectParameterError([] { Sond(SondSettings{}); }, "a", "of Sond is required");
  ExpectParameterError(
      [] {
        StandardBlocks().Make("Sond", {{"a", 0.5}, {"b", 1.0}, {"c", 1.0}});
      },
      "sigma", "Sond needs parameter 'sigma'");
}

// sigma = 2, zeta = 0.75: z2' = -4 e - 3 z2.
TEST(LinearTd, HandWorkedAcceleration) {
  const LinearTd td(LinearTdSettings{.sigma = 2, .zeta = 0.75});
  EXPECT_TRUE(VectorNear(Rate(td, 0.5, 1, 1), Vec({1, -4 * 0.5 - 3}), 1e-15));
  EXPECT_TRUE(VectorNear(Rate(td, 1, 0.5, -1), Vec({-1, 4 * 0.5 + 3}), 1e-15));
  ExpectParameterError([] { LinearTd(LinearTdSettings{.sigma = 2, .zeta = 0}); }, "zeta",
                       "must be positive");
  ExpectParameterError([] { LinearTd(LinearTdSettings{.sigma = 2}); }, "zeta",
                       "of LinearTd is required");
}

// r0 = 2, h0 = 0.5: the state relative to the reference is (2.3, -1.6), where fhan = -0.8
// (worked out in fal_test.cc).
TEST(FhanTd, AccelerationIsFhanOfTheError) {
  const FhanTd td(FhanTdSettings{.r0 = 2, .h0 = 0.5});
  EXPECT_TRUE(VectorNear(Rate(td, 1, 3.3, -1.6), Vec({-1.6, -0.8}), 1e-12));
  EXPECT_TRUE(VectorNear(Rate(td, -1, -4, 0), Vec({0, 2}), 1e-12));
  ExpectParameterError([] { FhanTd(FhanTdSettings{.r0 = -1, .h0 = 0.5}); }, "r0",
                       "must be positive");
  ExpectParameterError([] { FhanTd(FhanTdSettings{.r0 = 2, .h0 = 0}); }, "h0", "must be positive");
  ExpectParameterError([] { FhanTd(FhanTdSettings{.r0 = 2}); }, "h0", "of FhanTd is required");
}

TEST(TrackingDifferentiators, ParametersPathMatchesTypedPath) {
  const Sond typed(PaperSond());
  const auto from_parameters = StandardBlocks().Make(
      "Sond", {{"a", 0.97893}, {"b", 5.58718}, {"c", 8.38639}, {"sigma", 26.5}});
  const auto fhan = StandardBlocks().Make("FhanTd", {{"r0", 2.0}, {"h0", 0.5}});
  EXPECT_TRUE(VectorNear(Rate(typed, 1, 0.3, 2),
                         Rate(dynamic_cast<const Sond&>(*from_parameters), 1, 0.3, 2), 0));
  EXPECT_TRUE(
      VectorNear(Rate(dynamic_cast<const FhanTd&>(*fhan), 1, 3.3, -1.6), Vec({-1.6, -0.8}), 1e-12));
}

}  // namespace
}  // namespace blocksim
