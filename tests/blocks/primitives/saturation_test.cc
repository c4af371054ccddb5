#include "blocks/nonlinear/saturation.h"

#include <gtest/gtest.h>

#include <cmath>

#include "blocks/standard_blocks.h"
#include "core/block_harness.h"
#include "tests/blocks/block_test_util.h"

namespace blocksim {
namespace {

using testing::ExpectParameterError;
using testing::ExpectVectorNear;
using testing::Vec;

// The +-12 V limiter.
const SaturationSettings kLimit = {.lower = -12, .upper = 12};

// The limiter evaluated as at the start of a major step (modes = signs of g).
double Limit(double u) {
  const Saturation limiter(kLimit);
  return BlockHarness(limiter).SetInput(0, u).SetModesFromZeroCrossings().OutputValue(0);
}

TEST(Saturation, ZeroCrossingsAreTheDistancesToBothEdges) {
  const Saturation limiter(kLimit);
  ASSERT_EQ(limiter.num_zero_crossings(), 2);
  // u = 5: g0 = 5 - 12 = -7, g1 = 5 + 12 = 17.
  ExpectVectorNear(BlockHarness(limiter).SetInput(0, 5.0).ZeroCrossings(), Vec({-7, 17}));
}

TEST(Saturation, ClipsAboveAndBelowAndPassesBetween) {
  EXPECT_EQ(Limit(20), 12);    // g = [8, 32]: modes [+1, +1] -> upper
  EXPECT_EQ(Limit(-20), -12);  // g = [-32, -8]: modes [-1, -1] -> lower
  EXPECT_EQ(Limit(5), 5);      // g = [-7, 17]: modes [-1, +1] -> u
  EXPECT_EQ(Limit(-3.5), -3.5);
  // On an edge its mode is 0 and the input passes, which equals the limit there.
  EXPECT_EQ(Limit(12), 12);    // g = [0, 24]: modes [0, +1]
  EXPECT_EQ(Limit(-12), -12);  // g = [-24, 0]: modes [-1, 0]
}

TEST(Saturation, BranchFollowsTheHeldModes) {
  const Saturation limiter(kLimit);
  // Saturated at the start of the step, still saturated at a trial point that dipped below 12.
  EXPECT_EQ(BlockHarness(limiter).SetInput(0, 11.9).SetMode(0, 1).SetMode(1, 1).OutputValue(0), 12);
  // Linear at the start of the step: the trial point 12.5 passes until the crossing is located.
  EXPECT_EQ(BlockHarness(limiter).SetInput(0, 12.5).SetMode(0, -1).SetMode(1, 1).OutputValue(0),
            12.5);
  // Below the lower edge at the start of the step.
  EXPECT_EQ(BlockHarness(limiter).SetInput(0, -11).SetMode(0, -1).SetMode(1, -1).OutputValue(0),
            -12);
}

TEST(Saturation, VectorInputHasTwoCrossingsPerElement) {
  const auto limiter =
      StandardBlocks().Make("Saturation", {{"lower", 0.0}, {"upper", 1.0}, {"width", 2.0}});
  ASSERT_EQ(limiter->num_zero_crossings(), 4);
  BlockHarness h(*limiter);
  h.SetInput(0, Vec({1.5, 0.25}));
  // [1.5 - 1, 1.5 - 0, 0.25 - 1, 0.25 - 0]
  ExpectVectorNear(h.ZeroCrossings(), Vec({0.5, 1.5, -0.75, 0.25}));
  ExpectVectorNear(h.SetModesFromZeroCrossings().Output(0), Vec({1, 0.25}));
}

TEST(Saturation, OneSidedWithAnInfiniteLimit) {
  const Saturation floor(SaturationSettings{.lower = 0, .upper = INFINITY});
  BlockHarness h(floor);
  EXPECT_EQ(h.SetInput(0, 1e6).SetModesFromZeroCrossings().OutputValue(0), 1e6);
  EXPECT_EQ(h.SetInput(0, -2.0).SetModesFromZeroCrossings().OutputValue(0), 0);
}

TEST(Saturation, RejectsLimitsInTheWrongOrderAndBadWidths) {
  using S = SaturationSettings;
  ExpectParameterError([] { Saturation(S{.lower = 1, .upper = -1}); }, "lower",
                       "must be below upper");
  ExpectParameterError([] { Saturation(S{.lower = 2, .upper = 2}); }, "lower",
                       "must be below upper");
  ExpectParameterError([] { Saturation(S{.lower = INFINITY, .upper = INFINITY}); }, "lower",
                       "must be below upper, got lower = inf and upper = inf");
  ExpectParameterError([] { Saturation(S{.width = 0}); }, "width", "must be at least 1");
}

TEST(Saturation, RejectsANanLimit) {
  using S = SaturationSettings;
  ExpectParameterError([] { Saturation(S{.lower = NAN}); }, "lower",
                       "must be a number (not NaN), got nan");
  ExpectParameterError([] { Saturation(S{.upper = NAN}); }, "upper",
                       "must be a number (not NaN), got nan");
}

}  // namespace
}  // namespace blocksim
