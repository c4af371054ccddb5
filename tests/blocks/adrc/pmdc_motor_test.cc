#include "blocks/plants/pmdc_motor.h"

#include <gtest/gtest.h>

#include <random>

#include "blocks/plants/pmdc_motor_brunovsky.h"
#include "core/block_harness.h"
#include "tests/blocks/block_test_util.h"

namespace blocksim {
namespace {

using testing::ExpectParameterError;
using testing::Vec;
using testing::VectorNear;

// Round numbers for hand computation: R = 1, L = 0.5, Kb = 0.1, Kt = 0.2, J = 2, b = 0.1, N = 2.
PmdcConstants HandConstants() {
  return {.R = 1, .L = 0.5, .Kb = 0.1, .Kt = 0.2, .J = 2, .b = 0.1, .N = 2};
}

// w = 10 rad/s, i = 2 A, v = 12 V, T_ext = 3 N m, with the friction mode `mode` (Fc = 1).
BlockHarness& AtHandPoint(BlockHarness& h, double mode) {
  return h.SetInput(PmdcMotor::kVoltage, 12.0)
      .SetInput(PmdcMotor::kExternalTorque, 3.0)
      .SetContinuousState(Vec({10, 2}))
      .SetMode(0, mode);
}

// Mode +1: T_L = (3 + 1) / 2 = 2, w' = (0.2 * 2 - 2 - 0.1 * 10) / 2 = -1.3,
// i' = (-1 * 2 + 12 - 0.1 * 10) / 0.5 = 18.
TEST(PmdcMotor, HandWorkedDerivativesAndOutputs) {
  const PmdcMotor motor(PmdcMotorSettings{.motor = HandConstants(), .Fc = 1});
  BlockHarness h(motor);
  AtHandPoint(h, 1);
  EXPECT_TRUE(VectorNear(h.Derivatives(), Vec({-1.3, 18}), 1e-14));
  EXPECT_DOUBLE_EQ(h.OutputValue(PmdcMotor::kLoadSpeed), 5);
  EXPECT_DOUBLE_EQ(h.OutputValue(PmdcMotor::kMotorSpeed), 10);
  EXPECT_DOUBLE_EQ(h.OutputValue(PmdcMotor::kCurrent), 2);
  EXPECT_NEAR(h.OutputValue(PmdcMotor::kMotorAcceleration), -1.3, 1e-14);
  EXPECT_NEAR(h.OutputValue(PmdcMotor::kLoadAcceleration), -0.65, 1e-14);
  // b0 = Kt / (L J N) = 0.1; y'' = (Kt i' - b w') / (J N) = (3.6 + 0.13) / 4 = 0.9325;
  // x3 = 0.9325 - 0.1 * 12 = -0.2675.
  EXPECT_DOUBLE_EQ(motor.b0(), 0.1);
  EXPECT_NEAR(h.OutputValue(PmdcMotor::kDisturbance), -0.2675, 1e-14);
}

// The friction sign comes from the mode, not from the live speed (w = 10 throughout):
// mode -1: T_L = (3 - 1) / 2 = 1, w' = (0.4 - 1 - 1) / 2 = -0.8;
// mode 0 (sgn(0) = 0): T_L = 1.5, w' = -1.05.
TEST(PmdcMotor, FrictionFollowsTheMode) {
  const PmdcMotor motor(PmdcMotorSettings{.motor = HandConstants(), .Fc = 1});
  BlockHarness h(motor);
  EXPECT_NEAR(AtHandPoint(h, -1).Derivatives()[0], -0.8, 1e-14);
  EXPECT_NEAR(AtHandPoint(h, 0).Derivatives()[0], -1.05, 1e-14);
  EXPECT_NEAR(AtHandPoint(h, 1).Derivatives()[0], -1.3, 1e-14);
  EXPECT_NEAR(AtHandPoint(h, -1).OutputValue(PmdcMotor::kMotorAcceleration), -0.8, 1e-14);
}

TEST(PmdcMotor, ZeroCrossingIsTheSpeed) {
  const PmdcMotor motor(PmdcMotorSettings{.motor = HandConstants()});
  ASSERT_EQ(motor.num_zero_crossings(), 1);
  BlockHarness h(motor);
  h.SetContinuousState(Vec({-4, 1}));
  EXPECT_EQ(h.ZeroCrossings()[0], -4);
  // w = -4 < 0 gives mode -1: T_L = (0 - 1) / 2 = -0.5, w' = (0.2 + 0.5 + 0.4) / 2 = 0.55;
  // with mode 0 the friction is gone: w' = (0.2 + 0.4) / 2 = 0.3.
  h.SetModesFromZeroCrossings();
  EXPECT_NEAR(h.Derivatives()[0], 0.55, 1e-14);
  h.SetMode(0, 0);
  EXPECT_NEAR(h.Derivatives()[0], 0.3, 1e-14);
}

// With b0 given (0.05 instead of the motor's 0.1): x3 = 0.9325 - 0.05 * 12 = 0.3325.
TEST(PmdcMotor, DisturbanceRelativeToAGivenB0) {
  const PmdcMotor motor(PmdcMotorSettings{.motor = HandConstants(), .Fc = 1, .b0 = 0.05});
  BlockHarness h(motor);
  EXPECT_NEAR(AtHandPoint(h, 1).OutputValue(PmdcMotor::kDisturbance), 0.3325, 1e-14);
}

// Relative to the motor's own b0, x3 holds no v at all.
TEST(PmdcMotor, DisturbanceWithOwnB0IsFreeOfV) {
  const PmdcMotor motor(PmdcMotorSettings{});
  BlockHarness h(motor);
  h.SetContinuousState(Vec({30, 4})).SetInput(PmdcMotor::kExternalTorque, 0.5).SetMode(0, 1);
  const double x3_at_0 = h.SetInput(PmdcMotor::kVoltage, 0.0).OutputValue(PmdcMotor::kDisturbance);
  const double x3_at_12 =
      h.SetInput(PmdcMotor::kVoltage, 12.0).OutputValue(PmdcMotor::kDisturbance);
  EXPECT_NEAR(x3_at_0, x3_at_12, 1e-12);
}

// Without friction or load the steady state is w = Kt v / (R b + Kt Kb) = 2.4 / 0.12 = 20,
// i = b w / Kt = 10: both derivatives vanish there.
TEST(PmdcMotor, SteadyStateWithoutFriction) {
  const PmdcMotor motor(PmdcMotorSettings{.motor = HandConstants(), .Fc = 0});
  EXPECT_EQ(motor.num_zero_crossings(), 0);  // nothing switches without friction
  BlockHarness h(motor);
  h.SetInput(PmdcMotor::kVoltage, 12.0).SetContinuousState(Vec({20, 10}));
  EXPECT_TRUE(VectorNear(h.Derivatives(), Vec({0, 0}), 1e-14));
}

TEST(PmdcMotor, FeedthroughPerPort) {
  const PmdcMotor motor(PmdcMotorSettings{});
  for (int port : {PmdcMotor::kLoadSpeed, PmdcMotor::kMotorSpeed, PmdcMotor::kCurrent}) {
    EXPECT_FALSE(motor.output_port(port).feedthrough.DependsOn(PmdcMotor::kVoltage));
    EXPECT_FALSE(motor.output_port(port).feedthrough.DependsOn(PmdcMotor::kExternalTorque));
  }
  for (int port : {PmdcMotor::kMotorAcceleration, PmdcMotor::kLoadAcceleration}) {
    EXPECT_FALSE(motor.output_port(port).feedthrough.DependsOn(PmdcMotor::kVoltage));
    EXPECT_TRUE(motor.output_port(port).feedthrough.DependsOn(PmdcMotor::kExternalTorque));
  }
  EXPECT_TRUE(motor.output_port(PmdcMotor::kDisturbance).feedthrough.DependsOn(0));
  EXPECT_TRUE(motor.output_port(PmdcMotor::kDisturbance).feedthrough.DependsOn(1));
  EXPECT_EQ(motor.input_port(PmdcMotor::kVoltage).unit, "V");
  EXPECT_EQ(motor.input_port(PmdcMotor::kExternalTorque).unit, "N*m");
  EXPECT_EQ(motor.output_port(PmdcMotor::kLoadSpeed).unit, "rad/s");
}

TEST(PmdcMotor, PaperDefaults) {
  const PmdcMotor motor(Parameters{});
  EXPECT_NEAR(motor.b0(), 1.75512, 5e-6);  // Kt / (L J N) for the paper's motor
  EXPECT_TRUE(VectorNear(motor.continuous_initial_state(), Vec({0, 0}), 0));
  const PmdcMotor started(Parameters{{"w0", 3.0}, {"i0", -1.0}});
  EXPECT_TRUE(VectorNear(started.continuous_initial_state(), Vec({3, -1}), 0));
}

TEST(PmdcMotor, ParameterErrors) {
  ExpectParameterError([] { PmdcMotor(Parameters{{"L", 0.0}}); }, "L");
  ExpectParameterError([] { PmdcMotor(Parameters{{"J", -1.0}}); }, "J");
  ExpectParameterError([] { PmdcMotor(Parameters{{"N", 0.0}}); }, "N");
  ExpectParameterError([] { PmdcMotor(Parameters{{"R", -0.1}}); }, "R");
  ExpectParameterError([] { PmdcMotor(Parameters{{"Fc", -1.0}}); }, "Fc");
  ExpectParameterError([] { PmdcMotor(Parameters{{"w0", NAN}}); }, "w0");
  ExpectParameterError([] { PmdcMotor(Parameters{{"Kt", 0.0}}); }, "Kt");
  ExpectParameterError([] { PmdcMotor(Parameters{{"J_m", 1.0}}); }, "J_m");
}

// a1 = (R b + Kt Kb) / (L J) = 0.12, a2 = (L b + R J) / (L J) = 2.05, Kt / (L J) = 0.2.
// At x = (10, -1.3), v = 12, d = -2: x2' = -1.2 + 2.665 + 0.2 * 10 = 3.465.
TEST(PmdcMotorBrunovsky, HandWorkedDerivatives) {
  const PmdcMotorBrunovsky motor(PmdcMotorBrunovskySettings{.motor = HandConstants()});
  BlockHarness h(motor);
  h.SetInput(PmdcMotorBrunovsky::kVoltage, 12.0)
      .SetInput(PmdcMotorBrunovsky::kDisturbance, -2.0)
      .SetContinuousState(Vec({10, -1.3}));
  EXPECT_TRUE(VectorNear(h.Derivatives(), Vec({-1.3, 3.465}), 1e-14));
  EXPECT_DOUBLE_EQ(h.OutputValue(PmdcMotorBrunovsky::kLoadSpeed), 5);
  EXPECT_DOUBLE_EQ(h.OutputValue(PmdcMotorBrunovsky::kMotorSpeed), 10);
  EXPECT_DOUBLE_EQ(h.OutputValue(PmdcMotorBrunovsky::kMotorAcceleration), -1.3);
  for (int port = 0; port < motor.num_outputs(); ++port) {
    EXPECT_FALSE(motor.output_port(port).feedthrough.DependsOn(0));
    EXPECT_FALSE(motor.output_port(port).feedthrough.DependsOn(1));
  }
}

// Appendix A's transformation, pointwise: for a constant load (T_L' = 0) and no friction, the
// physical form's w'' = N (x3 + b0 v) at (w, i) equals the Brunovsky x2' at (w, w') with
// d = -(R / Kt) T_L.
TEST(PmdcMotorBrunovsky, AgreesWithThePhysicalFormPointwise) {
  const PmdcMotor physical(PmdcMotorSettings{.Fc = 0});
  const PmdcMotorBrunovsky brunovsky(PmdcMotorBrunovskySettings{});
  const PmdcConstants c;
  std::mt19937 random(5);
  std::uniform_real_distribution<double> value(-20, 20);
  for (int k = 0; k < 100; ++k) {
    const double w = value(random), i = value(random), v = value(random), t_ext = value(random);
    BlockHarness p(physical);
    p.SetInput(PmdcMotor::kVoltage, v).SetInput(PmdcMotor::kExternalTorque, t_ext);
    p.SetContinuousState(Vec({w, i}));
    const double dw = p.OutputValue(PmdcMotor::kMotorAcceleration);
    const double ddw = c.N * (p.OutputValue(PmdcMotor::kDisturbance) + physical.b0() * v);
    BlockHarness b(brunovsky);
    b.SetInput(PmdcMotorBrunovsky::kVoltage, v)
        .SetInput(PmdcMotorBrunovsky::kDisturbance, -(c.R / c.Kt) * t_ext / c.N)
        .SetContinuousState(Vec({w, dw}));
    EXPECT_TRUE(VectorNear(b.Derivatives(), Vec({dw, ddw}), 1e-10 * (1 + std::abs(ddw))));
  }
}

TEST(PmdcMotorBrunovsky, ParameterErrors) {
  ExpectParameterError([] { PmdcMotorBrunovsky(Parameters{{"L", -1.0}}); }, "L");
  ExpectParameterError([] { PmdcMotorBrunovsky(Parameters{{"dw0", INFINITY}}); }, "dw0");
  ExpectParameterError([] { PmdcMotorBrunovsky(Parameters{{"Fc", 1.0}}); }, "Fc");
}

}  // namespace
}  // namespace blocksim
