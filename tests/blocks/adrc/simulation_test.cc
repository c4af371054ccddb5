// The ADRC blocks in closed and open loops, integrated by the simulator with fixed-step RK4.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "blocks/adrc/fhan_td.h"
#include "blocks/adrc/leso.h"
#include "blocks/adrc/nleso.h"
#include "blocks/adrc/sond.h"
#include "blocks/indices/iae.h"
#include "blocks/indices/itae.h"
#include "blocks/plants/pmdc_motor.h"
#include "blocks/plants/pmdc_motor_brunovsky.h"
#include "core/compiled_model.h"
#include "core/simulator.h"
#include "core/step_profile.h"
#include "tests/blocks/adrc/simulation_test_blocks.h"
#include "tests/blocks/adrc/test_motors.h"

namespace blocksim {
namespace {

using testing::BrunovskySettings;
using testing::ExactSecondOrderPlant;
using testing::FunctionSource;
using testing::MotorEnergyAudit;
using testing::MotorSettings;
using testing::PaperMotor;

SimulatorConfig Rk4(double stop, double step = 1e-4) {
  SimulatorConfig config;
  config.solver = "rk4";
  config.stop = stop;
  config.step = step;
  return config;
}

// Runs `diagram` and returns the final value of each logged signal (one element each).
std::vector<double> FinalValues(Diagram diagram, const SimulatorConfig& config,
                                const std::vector<std::string>& signals) {
  CompiledModel model = CompiledModel::Compile(std::move(diagram));
  std::vector<LogRequest> logs;
  for (const std::string& signal : signals) logs.push_back({signal, 0, signal});
  Simulator simulator(model, config, logs);
  simulator.Run();
  std::vector<double> values;
  for (size_t k = 0; k < signals.size(); ++k) {
    values.push_back(simulator.log().value(simulator.log().rows() - 1, k));
  }
  return values;
}

// A Leso on the plant it assumes (y'' = b0 u + d, d constant) has linear error dynamics with
// all poles at -w0 and no forcing (d' = 0), so its error decays like t^2 e^(-w0 t): from
// |e(0)| ~ 1 with w0 = 20, below 1e-20 by t = 3 s. What remains is the RK4 error, far below the
// tolerance.
TEST(LesoSimulation, ConvergesToTheTrueStateAndDisturbance) {
  for (const bool nonlinear : {false, true}) {
    Diagram d("leso_on_exact_plant");
    d.Add("u", std::make_unique<FunctionSource>([](double t) { return std::sin(3 * t); }));
    d.Add<ExactSecondOrderPlant>("plant", 2.0, 0.7, 0.2, -0.1);
    if (nonlinear) {
      // The paper's shape of g (Section 6).
      NlesoSettings s;
      s.w0 = 20;
      s.b0 = 2;
      s.c = {0.5, 0.125, 0.0625};
      s.K_alpha = 0.99927;
      s.alpha = 0.301361;
      s.K_beta = 0.38;
      s.beta_exponent = 0.305151;
      d.Add<Nleso>("eso", s);
    } else {
      d.Add<Leso>("eso", LesoSettings{.w0 = 20, .b0 = 2});
    }
    d.Connect("u.y", "plant.u");
    d.Connect("u.y", "eso.u");
    d.Connect("plant.y", "eso.y");
    CompiledModel model = CompiledModel::Compile(std::move(d));
    Simulator simulator(model, Rk4(nonlinear ? 8 : 3),
                        {{"eso.xhat", -1, "xhat"}, {"plant.x", -1, "x"}});
    simulator.Run();
    const SignalLog& log = simulator.log();
    const size_t last = log.rows() - 1;
    for (int k = 0; k < 3; ++k) {
      const double truth = log.value(last, 3 + k);
      // The Nleso converges too, but the slope of its |e|^alpha term grows without bound as
      // e -> 0, so a fixed step leaves a small chattering residual (about 1e-5 here): it is
      // checked for convergence, not to the last digit.
      EXPECT_NEAR(log.value(last, k), truth, nonlinear ? 1e-3 : 1e-9)
          << (nonlinear ? "Nleso" : "Leso") << " xhat" << k + 1;
    }
  }
}

// Without friction or load, v = 12 V settles at w = Kt v / (R b + Kt Kb), i = b w / Kt. The
// slowest mode of the paper's motor decays like e^(-0.81 t) (eigenvalues of
// s^2 + (R/L + b/J) s + (R b + Kt Kb)/(L J) = s^2 + 1.615 s + 6.51), so after 30 s the
// transient is below 1e-10 relative.
TEST(PmdcMotorSimulation, SteadyStateWithoutFriction) {
  const PmdcConstants c = PaperMotor();
  Diagram d("steady_state");
  d.Add("v", std::make_unique<FunctionSource>([](double) { return 12.0; }, "V"));
  d.Add("load", std::make_unique<FunctionSource>([](double) { return 0.0; }, "N*m"));
  d.Add<PmdcMotor>("motor", MotorSettings(c, 0));
  d.Connect("v.y", "motor.v");
  d.Connect("load.y", "motor.T_ext");
  const auto final = FinalValues(std::move(d), Rk4(30), {"motor.w", "motor.i", "motor.y"});
  const double w = c.Kt * 12 / (c.R * c.b + c.Kt * c.Kb);
  EXPECT_NEAR(final[0], w, 1e-9 * w);
  EXPECT_NEAR(final[1], c.b * w / c.Kt, 1e-9 * w);
  EXPECT_NEAR(final[2], w / c.N, 1e-9 * w);
}

// The energy balance v i = R i^2 + b w^2 + T_L w + d/dt(J w^2/2 + L i^2/2) + (Kb - Kt) w i,
// integrated by the solver alongside the motor (MotorEnergyAudit, with the live |w| in its
// friction term), must match the stored energy E(T) - E(0). A sinusoidal voltage makes the
// motor reverse and, where its torque cannot overcome Fc, stick at w = 0 with the friction
// chattering. Away from zero speed the engine cuts steps at each located crossing, so RK4
// integrates a smooth right-hand side on both sides (error ~ h^4). The motor's friction differs
// from the audit's only in steps that start with the mode at 0 (sliding, after an event) or
// let w change sign unseen from mode 0: in each, |w| <= h max|w'|, so the mismatch is at most
// 2 (Fc / N) h max|w'| per step of length h, and there is at most one such step per event:
//   |balance - (E(T) - E(0))| <= 2 (Fc / N) h^2 max|w'| (events + 1).
// A friction term of the wrong sign would leave (2 Fc / N) int |w| dt, about 10 J here.
TEST(PmdcMotorSimulation, EnergyBalanceHolds) {
  const PmdcConstants c = PaperMotor();
  const double Fc = 1, h = 1e-4;
  Diagram d("energy");
  d.Add("v", std::make_unique<FunctionSource>([](double t) { return 12 * std::sin(3 * t); }, "V"));
  d.Add("load",
        std::make_unique<FunctionSource>([](double t) { return 0.5 + 0.3 * std::sin(t); }, "N*m"));
  d.Add<PmdcMotor>("motor", MotorSettings(c, Fc));
  d.Add<MotorEnergyAudit>("audit", c, Fc);
  d.Connect("v.y", "motor.v");
  d.Connect("load.y", "motor.T_ext");
  d.Connect("v.y", "audit.v");
  d.Connect("load.y", "audit.T_ext");
  d.Connect("motor.w", "audit.w");
  d.Connect("motor.i", "audit.i");
  CompiledModel model = CompiledModel::Compile(std::move(d));
  Simulator simulator(model, Rk4(6, h),
                      {{"motor.w", 0, "w"},
                       {"motor.i", 0, "i"},
                       {"motor.dw", 0, "dw"},
                       {"audit.balance", 0, "balance"}});
  const RunStats stats = simulator.Run();
  EXPECT_GT(stats.events, 4);  // the speed reversed several times
  const SignalLog& log = simulator.log();
  const size_t last = log.rows() - 1;
  double max_dw = 0;
  for (size_t row = 0; row < log.rows(); ++row)
    max_dw = std::max(max_dw, std::abs(log.value(row, 2)));
  auto energy = [&](size_t row) {
    const double w = log.value(row, 0), i = log.value(row, 1);
    return c.J * w * w / 2 + c.L * i * i / 2;
  };
  const double bound = 2 * (Fc / c.N) * h * h * max_dw * static_cast<double>(stats.events + 1);
  EXPECT_NEAR(log.value(last, 3), energy(last) - energy(0), bound);
}

// The paper's motor at rest under a constant voltage v, no load, Fc = 1 N m. While static
// friction holds it, w = 0 and L i' = v - R i, so i(t) = (v / R)(1 - e^(-R t / L)); the
// friction holds while the torque it must cancel, N Kt i (load side), is at most Fc, i.e. up to
// i = Fc / (N Kt) = 0.28054 A. Each solver, logging every 1e-3 s, must keep w exactly 0 while
// it holds and let the motor go at the analytic breakaway time.
struct StictionRun {
  std::vector<double> times;
  std::vector<double> speeds;
  std::vector<double> events;  // located event times
};

StictionRun RunMotorFromRest(const std::string& solver, double v, double stop) {
  Diagram d("stiction");
  d.Add("v", std::make_unique<FunctionSource>([v](double) { return v; }, "V"));
  d.Add("load", std::make_unique<FunctionSource>([](double) { return 0.0; }, "N*m"));
  d.Add<PmdcMotor>("motor", MotorSettings(PaperMotor(), 1.0));
  d.Connect("v.y", "motor.v");
  d.Connect("load.y", "motor.T_ext");
  CompiledModel model = CompiledModel::Compile(std::move(d));
  SimulatorConfig config = Rk4(stop, 1e-3);
  config.solver = solver;
  config.output_step = 1e-3;
  Simulator simulator(model, config, {{"motor.w", 0, "w"}});
  simulator.EnableStepProfile(true);
  simulator.Run();
  StictionRun run{simulator.log().times(), simulator.log().Column(0), {}};
  for (const ProfiledEvent& event : simulator.step_profile()->events) {
    run.events.push_back(event.time);
  }
  return run;
}

const char* const kEverySolver[] = {"euler", "rk4", "dopri5", "cash_karp54", "rosenbrock4"};

// v = 0.04 V: i tends to v / R = 0.2569 A < 0.28054 A, so the motor never moves.
TEST(PmdcMotorSimulation, StaticFrictionHoldsTheMotorExactlyStill) {
  for (const char* solver : kEverySolver) {
    const StictionRun run = RunMotorFromRest(solver, 0.04, 10);
    ASSERT_FALSE(run.speeds.empty()) << solver;
    EXPECT_EQ(*std::max_element(run.speeds.begin(), run.speeds.end()), 0.0) << solver;
    EXPECT_EQ(*std::min_element(run.speeds.begin(), run.speeds.end()), 0.0) << solver;
    EXPECT_TRUE(run.events.empty()) << solver;
  }
}

// v = 0.1 V: i reaches 0.28054 A at t_b = -(L / R) ln(1 - R Fc / (N Kt v)) = 3.0235 s; w is 0
// before it and positive after it. Solvers with stages inside a step see the motor break away
// there and locate it as the run's first event; euler's one stage sees it only at the next
// step's start, where the mode changes by the exact-zero rule (docs/engine.md), one step late.
TEST(PmdcMotorSimulation, MotorBreaksAwayAtTheAnalyticTime) {
  const PmdcConstants c = PaperMotor();
  const double v = 0.1;
  const double breakaway = -(c.L / c.R) * std::log(1 - c.R * 1.0 / (c.N * c.Kt * v));
  ASSERT_NEAR(breakaway, 3.0235, 1e-4);
  for (const char* solver : kEverySolver) {
    const bool euler = std::string(solver) == "euler";
    const StictionRun run = RunMotorFromRest(solver, v, 4);
    if (!euler) {
      ASSERT_FALSE(run.events.empty()) << solver;
      EXPECT_NEAR(run.events.front(), breakaway, 1e-6) << solver;
    }
    // Euler's late step is 1e-3 s, and its current is off by O(h) relative.
    const double tolerance = euler ? 3e-3 : 1e-6;
    for (size_t row = 0; row < run.times.size(); ++row) {
      if (run.times[row] < breakaway - tolerance) {
        EXPECT_EQ(run.speeds[row], 0.0) << solver << " t = " << run.times[row];
      } else if (run.times[row] > breakaway + tolerance) {
        EXPECT_GT(run.speeds[row], 0.0) << solver << " t = " << run.times[row];
      }
    }
  }
}

// Appendix A: with smooth T_ext = 0.5 sin(2t) and no friction, the Brunovsky form driven by
// d = -(R/Kt) T_L - (L/Kt) T_L', T_L = T_ext / N, is the same system as the physical form. Both
// start at rest, consistently: w'(0) = (Kt i(0) - T_L(0) - b w(0)) / J = 0.
TEST(PmdcMotorSimulation, BrunovskyFormAgreesForSmoothLoad) {
  const PmdcConstants c = PaperMotor();
  Diagram d("forms");
  d.Add("v", std::make_unique<FunctionSource>([](double t) { return 6 + 6 * std::sin(t); }, "V"));
  d.Add("load",
        std::make_unique<FunctionSource>([](double t) { return 0.5 * std::sin(2 * t); }, "N*m"));
  d.Add("d", std::make_unique<FunctionSource>(
                 [c](double t) {
                   const double load = 0.5 * std::sin(2 * t) / c.N;
                   const double load_rate = std::cos(2 * t) / c.N;
                   return -(c.R / c.Kt) * load - (c.L / c.Kt) * load_rate;
                 },
                 "V"));
  d.Add<PmdcMotor>("physical", MotorSettings(c, 0));
  d.Add<PmdcMotorBrunovsky>("brunovsky", BrunovskySettings(c));
  d.Connect("v.y", "physical.v");
  d.Connect("load.y", "physical.T_ext");
  d.Connect("v.y", "brunovsky.v");
  d.Connect("d.y", "brunovsky.d");
  CompiledModel model = CompiledModel::Compile(std::move(d));
  Simulator simulator(model, Rk4(8),
                      {{"physical.y", 0, "physical"},
                       {"brunovsky.y", 0, "brunovsky"},
                       {"physical.dw", 0, "physical_dw"},
                       {"brunovsky.dw", 0, "brunovsky_dw"}});
  simulator.Run();
  const SignalLog& log = simulator.log();
  double largest = 0, worst = 0, worst_rate = 0;
  for (size_t row = 0; row < log.rows(); ++row) {
    largest = std::max(largest, std::abs(log.value(row, 0)));
    worst = std::max(worst, std::abs(log.value(row, 0) - log.value(row, 1)));
    worst_rate = std::max(worst_rate, std::abs(log.value(row, 2) - log.value(row, 3)));
  }
  EXPECT_GT(largest, 1);  // the motor did move
  EXPECT_LT(worst, 1e-9 * largest);
  EXPECT_LT(worst_rate, 1e-8 * largest);
}

// Han's TD reaches a unit step in about 2 sqrt(1 / r0) = 0.2 s (the bang-bang time of a double
// integrator with acceleration bound r0 = 100) without overshoot, and stays there.
TEST(TrackingDifferentiatorSimulation, FhanTdReachesAStepWithoutOvershoot) {
  Diagram d("fhan_td");
  d.Add("r", std::make_unique<FunctionSource>([](double) { return 1.0; }));
  d.Add<FhanTd>("td", FhanTdSettings{.r0 = 100, .h0 = 0.01});
  d.Connect("r.y", "td.r");
  CompiledModel model = CompiledModel::Compile(std::move(d));
  Simulator simulator(model, Rk4(1, 1e-4), {{"td.z1", 0, "z1"}, {"td.z2", 0, "z2"}});
  simulator.Run();
  const SignalLog& log = simulator.log();
  double peak = 0, at_half_second = 0;
  for (size_t row = 0; row < log.rows(); ++row) {
    peak = std::max(peak, log.value(row, 0));
    if (log.times()[row] <= 0.5) at_half_second = log.value(row, 0);
  }
  EXPECT_LT(peak, 1 + 1e-6);
  EXPECT_NEAR(at_half_second, 1, 1e-6);
  EXPECT_NEAR(log.value(log.rows() - 1, 1), 0, 1e-6);
}

// Sond tracks a constant reference without offset: near the target it is the linear filter
// s^2 + sigma s + sigma^2 (a b / c + 1 - a), damping 0.61 and natural frequency 21.7 rad/s for
// the paper's values, so after 3 s the error is below e^(-13 * 3) relative.
TEST(TrackingDifferentiatorSimulation, SondTracksWithoutOffset) {
  Diagram d("sond");
  d.Add("r", std::make_unique<FunctionSource>([](double) { return 1.0; }));
  d.Add<Sond>("td", SondSettings{.a = 0.97893, .b = 5.58718, .c = 8.38639, .sigma = 26.5});
  d.Connect("r.y", "td.r");
  const auto final = FinalValues(std::move(d), Rk4(3), {"td.z1", "td.z2"});
  EXPECT_NEAR(final[0], 1, 1e-12);
  EXPECT_NEAR(final[1], 0, 1e-10);
}

// ITAE of a constant error 1 over the window [2, 4] is int_2^4 t dt = 6. The steps (0.3 s) do
// not divide 2 or 4: the window edges must be time events for the result to be exact (RK4
// integrates the linear integrand t exactly).
TEST(PerformanceIndexSimulation, WindowEdgesLandExactly) {
  Diagram d("itae");
  d.Add("r", std::make_unique<FunctionSource>([](double) { return 1.0; }));
  d.Add("y", std::make_unique<FunctionSource>([](double) { return 0.0; }));
  d.Add<Itae>("windowed", IndexWindow{.t_start = 2, .t_stop = 4});
  d.Add<Itae>("whole");
  for (const char* index : {"windowed", "whole"}) {
    d.Connect("r.y", std::string(index) + ".r");
    d.Connect("y.y", std::string(index) + ".y");
  }
  const auto final = FinalValues(std::move(d), Rk4(5, 0.3), {"windowed.J", "whole.J"});
  EXPECT_NEAR(final[0], 6, 1e-12);
  EXPECT_NEAR(final[1], 12.5, 1e-12);  // int_0^5 t dt
}

// IAE of sin(t) over [0, 2 pi] is 4; |sin| has a kink at pi, which costs RK4 O(h^2) there but
// needs no event.
TEST(PerformanceIndexSimulation, IaeOfASine) {
  Diagram d("iae");
  d.Add("r", std::make_unique<FunctionSource>([](double t) { return std::sin(t); }));
  d.Add("y", std::make_unique<FunctionSource>([](double) { return 0.0; }));
  d.Add<Iae>("iae");
  d.Connect("r.y", "iae.r");
  d.Connect("y.y", "iae.y");
  const auto final = FinalValues(std::move(d), Rk4(2 * std::numbers::pi, 1e-3), {"iae.J"});
  EXPECT_NEAR(final[0], 4, 1e-6);
}

}  // namespace
}  // namespace blocksim
