#include <gtest/gtest.h>

#include <cmath>

#include "blocks/indices/iae.h"
#include "blocks/indices/ise.h"
#include "blocks/indices/isu.h"
#include "blocks/indices/itae.h"
#include "blocks/standard_blocks.h"
#include "core/block_harness.h"
#include "tests/blocks/block_test_util.h"

namespace blocksim {
namespace {

using testing::ExpectParameterError;
using testing::Vec;

// J' at time t for inputs (r, y), with every mode set as the engine would at that time.
double ErrorRate(const PerformanceIndex& index, double t, double r, double y) {
  BlockHarness h(index);
  h.SetTime(t).SetInput("r", r).SetInput("y", y).SetModesFromZeroCrossings();
  return h.Derivatives()[0];
}

// t = 2, r = 1: |r - y| = 0.75 for y = 0.25 and for y = 1.75 (both signs), 0 for y = r.
TEST(Itae, TimeWeightedAbsoluteError) {
  const Itae itae;
  EXPECT_DOUBLE_EQ(ErrorRate(itae, 2, 1, 0.25), 1.5);
  EXPECT_DOUBLE_EQ(ErrorRate(itae, 2, 1, 1.75), 1.5);
  EXPECT_EQ(ErrorRate(itae, 2, 1, 1), 0);
  // The window starts at 0 by default; at t = 0 the mode is 0, which counts as inside.
  EXPECT_EQ(ErrorRate(itae, 0, 1, 0), 0);  // the weight t is 0 there
  EXPECT_DOUBLE_EQ(ErrorRate(itae, 1e-3, 1, 0), 1e-3);
}

TEST(Iae, AbsoluteError) {
  const Iae iae;
  EXPECT_DOUBLE_EQ(ErrorRate(iae, 2, 1, 0.25), 0.75);
  EXPECT_DOUBLE_EQ(ErrorRate(iae, 2, 1, 1.75), 0.75);
  EXPECT_EQ(ErrorRate(iae, 2, 1, 1), 0);
}

TEST(Ise, SquaredError) {
  const Ise ise;
  EXPECT_DOUBLE_EQ(ErrorRate(ise, 2, 1, 0.25), 0.5625);
  EXPECT_DOUBLE_EQ(ErrorRate(ise, 2, 1, 1.75), 0.5625);
}

TEST(Isu, SquaredControl) {
  const Isu isu;
  BlockHarness h(isu);
  h.SetTime(1).SetInput("u", -3.0).SetModesFromZeroCrossings();
  EXPECT_DOUBLE_EQ(h.Derivatives()[0], 9);
  h.SetInput("u", 3.0);
  EXPECT_DOUBLE_EQ(h.Derivatives()[0], 9);
}

TEST(PerformanceIndex, OutputIsTheStateStartingAtZero) {
  const Isu isu;
  EXPECT_EQ(isu.continuous_initial_state()[0], 0);
  BlockHarness h(isu);
  h.SetContinuousState(Vec({4.5}));
  EXPECT_EQ(h.OutputValue("J"), 4.5);
  EXPECT_FALSE(isu.output_port(0).feedthrough.DependsOn(0));
  EXPECT_EQ(isu.output_port(0).role, OutputRole::kPerformanceIndex);
}

// Window [1, 3]: the integrand is on from the step that starts at 1 to the step that ends at 3.
TEST(PerformanceIndex, WindowFollowsTheModes) {
  const Iae iae(IndexWindow{.t_start = 1, .t_stop = 3});
  ASSERT_EQ(iae.num_zero_crossings(), 2);
  EXPECT_EQ(ErrorRate(iae, 0.5, 1, 0), 0);
  EXPECT_EQ(ErrorRate(iae, 1, 1, 0), 1);  // g0 = 0: mode 0 is inside
  EXPECT_EQ(ErrorRate(iae, 2, 1, 0), 1);
  EXPECT_EQ(ErrorRate(iae, 3, 1, 0), 0);  // g1 = 0: mode 0 is outside
  EXPECT_EQ(ErrorRate(iae, 4, 1, 0), 0);
  // A solver stage at t = 3 inside the step that ends there keeps that step's modes (-1 for g1).
  BlockHarness h(iae);
  h.SetTime(3).SetInput("r", 1.0).SetInput("y", 0.0).SetMode(0, 1).SetMode(1, -1);
  EXPECT_EQ(h.Derivatives()[0], 1);
  EXPECT_TRUE(testing::VectorNear(h.ZeroCrossings(), Vec({2, 0}), 0));
}

TEST(PerformanceIndex, WindowEdgesAreTimeEvents) {
  const Itae itae(IndexWindow{.t_start = 1, .t_stop = 3});
  EXPECT_EQ(itae.NextTimeEvent(0), 1);
  EXPECT_EQ(itae.NextTimeEvent(1), 3);
  EXPECT_EQ(itae.NextTimeEvent(2.5), 3);
  EXPECT_EQ(itae.NextTimeEvent(3), kNever);
  EXPECT_EQ(Itae().NextTimeEvent(0.5), kNever);
  EXPECT_EQ(Itae().num_zero_crossings(), 1);
}

TEST(PerformanceIndex, ParameterErrors) {
  ExpectParameterError([] { Itae(IndexWindow{.t_start = 2, .t_stop = 1}); }, "t_stop",
                       "must be later than t_start = 2");
  ExpectParameterError([] { Isu(IndexWindow{.t_start = 1, .t_stop = 1}); }, "t_stop");
  ExpectParameterError([] { Iae(IndexWindow{.t_start = -kNever}); }, "t_start", "must be finite");
  ExpectParameterError([] { Ise(IndexWindow{.t_stop = NAN}); }, "t_stop", "not NaN");
  ExpectParameterError([] { StandardBlocks().Make("Ise", {{"t_stop", -1.0}}); }, "t_stop");
}

}  // namespace
}  // namespace blocksim
