#include "blocks/plants/pmdc_motor.h"

#include <gtest/gtest.h>

#include <random>

#include "blocks/plants/pmdc_motor_brunovsky.h"
#include "blocks/standard_blocks.h"
#include "core/block_harness.h"
#include "tests/blocks/adrc/test_motors.h"
#include "tests/blocks/block_test_util.h"

namespace blocksim {
namespace {

using testing::BrunovskySettings;
using testing::ExampleWith;
using testing::ExpectParameterError;
using testing::MotorSettings;
using testing::PaperMotor;
using testing::Vec;
using testing::VectorNear;

// Round numbers for hand computation: R = 1, L = 0.5, Kb = 0.1, Kt = 0.2, J = 2, b = 0.1, N = 2.
PmdcConstants HandConstants() {
  return {.R = 1, .L = 0.5, .Kb = 0.1, .Kt = 0.2, .J = 2, .b = 0.1, .N = 2};
}

// w = 10 rad/s, i = 2 A, v = 12 V, T_ext = 3 N m, with the friction mode `mode` (Fc = 1).
BlockHarness& AtHandPoint(BlockHarness& h, double mode) {
  return h.SetInput("v", 12.0)
      .SetInput("T_ext", 3.0)
      .SetContinuousState(Vec({10, 2}))
      .SetMode(0, mode);
}

// Mode +1: T_L = (3 + 1) / 2 = 2, w' = (0.2 * 2 - 2 - 0.1 * 10) / 2 = -1.3,
// i' = (-1 * 2 + 12 - 0.1 * 10) / 0.5 = 18.
TEST(PmdcMotor, HandWorkedDerivativesAndOutputs) {
  const PmdcMotor motor(MotorSettings(HandConstants(), 1));
  BlockHarness h(motor);
  AtHandPoint(h, 1);
  EXPECT_TRUE(VectorNear(h.Derivatives(), Vec({-1.3, 18}), 1e-14));
  EXPECT_DOUBLE_EQ(h.OutputValue("y"), 5);
  EXPECT_DOUBLE_EQ(h.OutputValue("w"), 10);
  EXPECT_DOUBLE_EQ(h.OutputValue("i"), 2);
  EXPECT_NEAR(h.OutputValue("dw"), -1.3, 1e-14);
  EXPECT_NEAR(h.OutputValue("dy"), -0.65, 1e-14);
  // b0 = Kt / (L J N) = 0.1; y'' = (Kt i' - b w') / (J N) = (3.6 + 0.13) / 4 = 0.9325;
  // x3 = 0.9325 - 0.1 * 12 = -0.2675.
  EXPECT_DOUBLE_EQ(motor.b0(), 0.1);
  EXPECT_NEAR(h.OutputValue("x3"), -0.2675, 1e-14);
}

// The friction sign comes from the mode, not from the live speed (w = 10 throughout):
// mode -1: T_L = (3 - 1) / 2 = 1, w' = (0.4 - 1 - 1) / 2 = -0.8.
TEST(PmdcMotor, FrictionFollowsTheMode) {
  const PmdcMotor motor(MotorSettings(HandConstants(), 1));
  BlockHarness h(motor);
  EXPECT_NEAR(AtHandPoint(h, -1).Derivatives()[0], -0.8, 1e-14);
  EXPECT_NEAR(AtHandPoint(h, 1).Derivatives()[0], -1.3, 1e-14);
  EXPECT_NEAR(AtHandPoint(h, -1).OutputValue("dw"), -0.8, 1e-14);
}

// Mode 0 of w is the motor at w = 0 with static friction. The torque the friction must cancel is
// N (Kt i - b w) - T_ext = 2 (0.2 i) here (w = 0, T_ext = 0); the second zero crossing is the
// margin Fc - |that torque|, and while its mode is not negative the friction holds the motor.
TEST(PmdcMotor, StaticFrictionHoldsUntilItsMarginCrosses) {
  const PmdcMotor motor(MotorSettings(HandConstants(), 1));
  BlockHarness h(motor);
  h.SetInput("v", 12.0).SetInput("T_ext", 0.0).SetContinuousState(Vec({0, 2}));
  // i = 2: the friction cancels 0.8 N m, a margin of 0.2; w' = 0 exactly, and so are dw and y''
  // (x3 = -b0 v = -0.1 * 12); i' = (-2 + 12) / 0.5 = 20 is unaffected.
  h.SetModesFromZeroCrossings();
  EXPECT_EQ(h.ZeroCrossings()[0], 0.0);
  EXPECT_NEAR(h.ZeroCrossings()[1], 0.2, 1e-15);
  EXPECT_EQ(h.Derivatives()[0], 0.0);
  EXPECT_NEAR(h.Derivatives()[1], 20, 1e-14);
  EXPECT_EQ(h.OutputValue("dw"), 0.0);
  EXPECT_NEAR(h.OutputValue("x3"), -1.2, 1e-14);
  // i = 5: 2 N m would be needed, a margin of -1. Past the located breakaway (margin mode -1)
  // the friction gives its limit of 1 against the motion it resists: T_L = 1 / 2,
  // w' = (0.2 * 5 - 0.5) / 2 = 0.25; reversed, i = -5: w' = -0.25.
  h.SetContinuousState(Vec({0, 5}));
  EXPECT_NEAR(h.ZeroCrossings()[1], -1, 1e-15);
  h.SetMode(1, -1);
  EXPECT_NEAR(h.Derivatives()[0], 0.25, 1e-14);
  h.SetContinuousState(Vec({0, -5}));
  EXPECT_NEAR(h.Derivatives()[0], -0.25, 1e-14);
  // A load torque adds to what the friction must hold: T_ext = -1.5 with i = 2 needs 2.3
  // (breaking away forwards: T_L = (-1.5 + 1) / 2 = -0.25, w' = (0.4 + 0.25) / 2 = 0.325);
  // T_ext = 1.5 needs |0.8 - 1.5| = 0.7, a margin of 0.3.
  h.SetContinuousState(Vec({0, 2})).SetInput("T_ext", -1.5);
  EXPECT_NEAR(h.Derivatives()[0], 0.325, 1e-14);
  h.SetInput("T_ext", 1.5);
  EXPECT_NEAR(h.ZeroCrossings()[1], 0.3, 1e-15);
  // Moving (w's mode +1), the margin stays at Fc: a torque past Fc in motion is no event.
  h.SetMode(0, 1).SetContinuousState(Vec({3, 50}));
  EXPECT_EQ(h.ZeroCrossings()[1], 1.0);
}

TEST(PmdcMotor, ZeroCrossingIsTheSpeed) {
  const PmdcMotor motor(MotorSettings(HandConstants(), 1));
  ASSERT_EQ(motor.num_zero_crossings(), 2);
  BlockHarness h(motor);
  h.SetContinuousState(Vec({-4, 1}));
  EXPECT_EQ(h.ZeroCrossings()[0], -4);
  // w = -4 < 0 gives mode -1: T_L = (0 - 1) / 2 = -0.5, w' = (0.2 + 0.5 + 0.4) / 2 = 0.55.
  h.SetModesFromZeroCrossings();
  EXPECT_NEAR(h.Derivatives()[0], 0.55, 1e-14);
}

// With b0 = 0.05 instead of the motor's 0.1: x3 = 0.9325 - 0.05 * 12 = 0.3325. b0 = 0 is a
// value like any other (x3 = y''), not a request for the motor's own.
TEST(PmdcMotor, DisturbanceRelativeToAGivenB0) {
  PmdcMotorSettings s = MotorSettings(HandConstants(), 1);
  s.b0 = 0.05;
  const PmdcMotor given(s);
  BlockHarness h(given);
  EXPECT_NEAR(AtHandPoint(h, 1).OutputValue("x3"), 0.3325, 1e-14);
  s.b0 = 0;
  const PmdcMotor zero(s);
  BlockHarness h_zero(zero);
  EXPECT_NEAR(AtHandPoint(h_zero, 1).OutputValue("x3"), 0.9325, 1e-14);
}

// Relative to the motor's own b0, x3 holds no v at all.
TEST(PmdcMotor, DisturbanceWithOwnB0IsFreeOfV) {
  const PmdcMotor motor(MotorSettings(PaperMotor(), 1));
  BlockHarness h(motor);
  h.SetContinuousState(Vec({30, 4})).SetInput("T_ext", 0.5).SetMode(0, 1);
  const double x3_at_0 = h.SetInput("v", 0.0).OutputValue("x3");
  const double x3_at_12 = h.SetInput("v", 12.0).OutputValue("x3");
  EXPECT_NEAR(x3_at_0, x3_at_12, 1e-12);
}

// Without friction or load the steady state is w = Kt v / (R b + Kt Kb) = 2.4 / 0.12 = 20,
// i = b w / Kt = 10: both derivatives vanish there.
TEST(PmdcMotor, SteadyStateWithoutFriction) {
  const PmdcMotor motor(MotorSettings(HandConstants(), 0));
  EXPECT_EQ(motor.num_zero_crossings(), 0);  // nothing switches without friction
  BlockHarness h(motor);
  h.SetInput("v", 12.0).SetContinuousState(Vec({20, 10}));
  EXPECT_TRUE(VectorNear(h.Derivatives(), Vec({0, 0}), 1e-14));
}

TEST(PmdcMotor, FeedthroughPerPort) {
  const PmdcMotor motor(MotorSettings(PaperMotor(), 1));
  const int v = motor.FindInput("v"), t_ext = motor.FindInput("T_ext");
  auto reads = [&](const char* output, int input) {
    return motor.output_port(motor.FindOutput(output)).feedthrough.DependsOn(input);
  };
  for (const char* port : {"y", "w", "i"}) {
    EXPECT_FALSE(reads(port, v)) << port;
    EXPECT_FALSE(reads(port, t_ext)) << port;
  }
  for (const char* port : {"dw", "dy"}) {
    EXPECT_FALSE(reads(port, v)) << port;
    EXPECT_TRUE(reads(port, t_ext)) << port;
  }
  EXPECT_TRUE(reads("x3", v));
  EXPECT_TRUE(reads("x3", t_ext));
  EXPECT_EQ(motor.input_port(v).unit, "V");
  EXPECT_EQ(motor.input_port(t_ext).unit, "N*m");
  EXPECT_EQ(motor.output_port(motor.FindOutput("y")).unit, "rad/s");
}

TEST(PmdcMotor, ExampleIsThePaperMotor) {
  const auto motor =
      StandardBlocks().Make("PmdcMotor", StandardBlocks().Find("PmdcMotor")->example);
  EXPECT_EQ(dynamic_cast<const PmdcMotor&>(*motor).b0(), 1.75512);
  EXPECT_TRUE(VectorNear(motor->continuous_initial_state(), Vec({0, 0}), 0));
  Parameters started = ExampleWith("PmdcMotor", "w0", 3.0);
  started.Set("i0", -1.0);
  EXPECT_TRUE(VectorNear(StandardBlocks().Make("PmdcMotor", started)->continuous_initial_state(),
                         Vec({3, -1}), 0));
}

TEST(PmdcMotor, ParameterErrors) {
  auto make = [](const char* name, double value) {
    StandardBlocks().Make("PmdcMotor", ExampleWith("PmdcMotor", name, value));
  };
  ExpectParameterError([&] { make("L", 0.0); }, "L", "must be positive");
  ExpectParameterError([&] { make("J", -1.0); }, "J", "must be positive");
  ExpectParameterError([&] { make("N", 0.0); }, "N", "must be positive");
  ExpectParameterError([&] { make("R", -0.1); }, "R", "must be non-negative");
  ExpectParameterError([&] { make("Fc", -1.0); }, "Fc", "must be non-negative");
  ExpectParameterError([&] { make("w0", NAN); }, "w0", "must be finite");
  ExpectParameterError([&] { make("Kt", 0.0); }, "Kt", "must be positive");
  ExpectParameterError([&] { make("J_m", 1.0); }, "J_m", "has no parameter");
}

// A motor has no neutral constants, friction or b0: each is required.
TEST(PmdcMotor, ConstantsAreRequired) {
  ExpectParameterError([] { PmdcMotor(PmdcMotorSettings{}); }, "R", "of PmdcMotor is required");
  PmdcMotorSettings no_friction = MotorSettings(PaperMotor(), NAN);
  ExpectParameterError([&] { PmdcMotor{no_friction}; }, "Fc", "of PmdcMotor is required");
  PmdcMotorSettings no_b0 = MotorSettings(PaperMotor(), 1);
  no_b0.b0 = NAN;
  ExpectParameterError([&] { PmdcMotor{no_b0}; }, "b0", "of PmdcMotor is required");
  ExpectParameterError([] { StandardBlocks().Make("PmdcMotor", PaperMotorParameters()); }, "Fc",
                       "PmdcMotor needs parameter 'Fc'");
}

// a1 = (R b + Kt Kb) / (L J) = 0.12, a2 = (L b + R J) / (L J) = 2.05, Kt / (L J) = 0.2.
// At x = (10, -1.3), v = 12, d = -2: x2' = -1.2 + 2.665 + 0.2 * 10 = 3.465.
TEST(PmdcMotorBrunovsky, HandWorkedDerivatives) {
  const PmdcMotorBrunovsky motor(BrunovskySettings(HandConstants()));
  BlockHarness h(motor);
  h.SetInput("v", 12.0).SetInput("d", -2.0).SetContinuousState(Vec({10, -1.3}));
  EXPECT_TRUE(VectorNear(h.Derivatives(), Vec({-1.3, 3.465}), 1e-14));
  EXPECT_DOUBLE_EQ(h.OutputValue("y"), 5);
  EXPECT_DOUBLE_EQ(h.OutputValue("w"), 10);
  EXPECT_DOUBLE_EQ(h.OutputValue("dw"), -1.3);
  for (int port = 0; port < motor.num_outputs(); ++port) {
    EXPECT_FALSE(motor.output_port(port).feedthrough.DependsOn(0));
    EXPECT_FALSE(motor.output_port(port).feedthrough.DependsOn(1));
  }
}

// Appendix A's transformation, pointwise: for a constant load (T_L' = 0) and no friction, the
// physical form's w'' = N (x3 + b0 v) at (w, i) equals the Brunovsky x2' at (w, w') with
// d = -(R / Kt) T_L.
TEST(PmdcMotorBrunovsky, AgreesWithThePhysicalFormPointwise) {
  const PmdcConstants c = PaperMotor();
  const PmdcMotor physical(MotorSettings(c, 0));
  const PmdcMotorBrunovsky brunovsky(BrunovskySettings(c));
  std::mt19937 random(5);
  std::uniform_real_distribution<double> value(-20, 20);
  for (int k = 0; k < 100; ++k) {
    const double w = value(random), i = value(random), v = value(random), t_ext = value(random);
    BlockHarness p(physical);
    p.SetInput("v", v).SetInput("T_ext", t_ext).SetContinuousState(Vec({w, i}));
    const double dw = p.OutputValue("dw");
    const double ddw = c.N * (p.OutputValue("x3") + physical.b0() * v);
    BlockHarness b(brunovsky);
    b.SetInput("v", v).SetInput("d", -(c.R / c.Kt) * t_ext / c.N).SetContinuousState(Vec({w, dw}));
    EXPECT_TRUE(VectorNear(b.Derivatives(), Vec({dw, ddw}), 1e-10 * (1 + std::abs(ddw))));
  }
}

TEST(PmdcMotorBrunovsky, ParameterErrors) {
  auto make = [](const char* name, double value) {
    StandardBlocks().Make("PmdcMotorBrunovsky", ExampleWith("PmdcMotorBrunovsky", name, value));
  };
  ExpectParameterError([&] { make("L", -1.0); }, "L", "must be positive");
  ExpectParameterError([&] { make("dw0", INFINITY); }, "dw0", "must be finite");
  ExpectParameterError([&] { make("Fc", 1.0); }, "Fc", "has no parameter");
  ExpectParameterError([] { PmdcMotorBrunovsky(PmdcMotorBrunovskySettings{}); }, "R",
                       "of PmdcMotorBrunovsky is required");
}

}  // namespace
}  // namespace blocksim
