#include "blocks/math/state_space.h"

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

// x'' + 3 x' + 2 x = u as [x; x']: A = [0 1; -2 -3], B = [0; 1], C = [1 0].
StateSpaceSettings SecondOrder(std::vector<double> d) {
  return {.A = {0, 1, -2, -3}, .B = {0, 1}, .C = {1, 0}, .D = std::move(d), .x0 = {0}};
}

TEST(StateSpace, StrictlyProperSystemHasNoFeedthrough) {
  const StateSpace system(SecondOrder({0}));
  EXPECT_EQ(system.continuous_state_size(), 2);
  EXPECT_FALSE(system.output_port(0).feedthrough.DependsOn(0));
  BlockHarness h(system);
  h.SetContinuousState(Vec({1, 2})).SetInput(0, 4.0);
  // dx = [2, -2 * 1 - 3 * 2 + 4] = [2, -4]; y = x1 = 1.
  ExpectVectorNear(h.Derivatives(), Vec({2, -4}));
  EXPECT_EQ(h.OutputValue(0), 1);
}

TEST(StateSpace, NonzeroDMakesFeedthrough) {
  const StateSpace system(SecondOrder({0.5}));
  EXPECT_TRUE(system.output_port(0).feedthrough.DependsOn(0));
  BlockHarness h(system);
  // y = 1 + 0.5 * 4 = 3
  EXPECT_EQ(h.SetContinuousState(Vec({1, 2})).SetInput(0, 4.0).OutputValue(0), 3);
}

TEST(StateSpace, MatricesAreRowMajorAndShapesComeFromTheirSizes) {
  // n = 2 from A's 4 elements, m = 2 from B's 4, p = 1 from C's 2: A = [1 2; 3 4],
  // B = [1 0; 0 2], C = [1 1], D = [0 3]. With x = [1, 0] and u = [1, 1]:
  // A x = [1, 3] (column-major reading would give [1, 2]), B u = [1, 2], so dx = [2, 5];
  // y = C x + D u = 1 + 3 = 4.
  const auto system = StandardBlocks().Make("StateSpace", {{"A", std::vector<double>{1, 2, 3, 4}},
                                                           {"B", std::vector<double>{1, 0, 0, 2}},
                                                           {"C", std::vector<double>{1, 1}},
                                                           {"D", std::vector<double>{0, 3}},
                                                           {"x0", std::vector<double>{1, 0}}});
  EXPECT_EQ(system->input_port(0).width, 2);
  EXPECT_EQ(system->output_port(0).width, 1);
  ExpectVectorNear(system->continuous_initial_state(), Vec({1, 0}));
  BlockHarness h(*system);
  h.SetInput(0, Vec({1, 1}));
  ExpectVectorNear(h.Derivatives(), Vec({2, 5}));
  EXPECT_EQ(h.OutputValue(0), 4);
}

TEST(StateSpace, SeveralInputsAndOutputs) {
  // n = 1, m = 2, p = 2: A = [-1], B = [1 -1], C = [2; 3], D = 0 (a zero 2 x 2 matrix).
  const StateSpace system(StateSpaceSettings{.A = {-1}, .B = {1, -1}, .C = {2, 3}, .x0 = {0.5}});
  EXPECT_FALSE(system.output_port(0).feedthrough.DependsOn(0));
  EXPECT_EQ(system.matrices().d, Eigen::MatrixXd::Zero(2, 2));
  BlockHarness h(system);
  h.SetInput(0, Vec({3, 1}));
  ExpectVectorNear(h.Derivatives(), Vec({-0.5 + 3 - 1}));  // -x + u1 - u2
  ExpectVectorNear(h.Output(0), Vec({1, 1.5}));            // [2 x, 3 x]
}

TEST(StateSpace, EmptyInitialStateStartsFromTheOrigin) {
  StateSpaceSettings settings = SecondOrder({0});
  settings.x0 = {};
  ExpectVectorNear(StateSpace(settings).continuous_initial_state(), Vec({0, 0}));
}

TEST(StateSpace, RejectsInconsistentShapes) {
  auto with = [](std::vector<double> StateSpaceSettings::*matrix, std::vector<double> value) {
    StateSpaceSettings settings = SecondOrder({0});
    settings.*matrix = std::move(value);
    return settings;
  };
  using S = StateSpaceSettings;
  ExpectParameterError([&] { StateSpace{with(&S::A, {1, 2, 3})}; }, "A", "n * n elements");
  ExpectParameterError([&] { StateSpace{with(&S::B, {1, 2, 3})}; }, "B", "n * m elements");
  ExpectParameterError([&] { StateSpace{with(&S::C, {1, 2, 3})}; }, "C", "p * n elements");
  ExpectParameterError([&] { StateSpace{with(&S::D, {1, 2})}; }, "D", "p * m = 1 elements");
  ExpectParameterError([&] { StateSpace{with(&S::x0, {1, 2, 3})}; }, "x0", "1 element or 2");
}

TEST(StateSpace, RequiresTheMatricesAndFiniteElements) {
  ExpectParameterError([] { StateSpace(StateSpaceSettings{.B = {1}, .C = {1}}); }, "A",
                       "is required");
  ExpectParameterError(
      [] {
        StandardBlocks().Make("StateSpace", {{"A", 1.0}, {"B", 1.0}});
      },
      "C", "needs parameter 'C'");
  ExpectParameterError([] { StateSpace(StateSpaceSettings{.A = {NAN}, .B = {1}, .C = {1}}); }, "A",
                       "must be finite in every element, got [nan]");
  ExpectParameterError(
      [] { StateSpace(StateSpaceSettings{.A = {-1}, .B = {1}, .C = {1}, .D = {INFINITY}}); }, "D",
      "must be finite in every element");
}

}  // namespace
}  // namespace blocksim
