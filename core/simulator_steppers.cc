// The Boost.Odeint steppers behind the solver names. Three shapes cover them:
//  - fixed (euler, rk4): steps on the grid start + k * step (TimeGrid), cut short at a limit;
//  - dense output (dopri5, rosenbrock4): adaptive, with an interpolant over each step;
//  - controlled (cash_karp54): adaptive without an interpolant; states inside a step come from a
//    fresh sub-step of the same method.
// rosenbrock4 lives in simulator_rosenbrock4.cc.

#include <algorithm>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <cstdint>

#include "core/base/errors.h"
#include "core/base/join_names.h"
#include "core/stepper.h"
#include "core/time_grid.h"

namespace blocksim {
namespace {

namespace odeint = boost::numeric::odeint;
using State = std::vector<double>;

// Steppers without an interpolant: the state inside the last step is a fresh sub-step of the
// plain method from the step's start, as accurate as a step of that size. A search inside the
// step may instead use a cubic Hermite through the step's ends (`hermite`): two derivative
// evaluations per step searched, against a whole sub-step for each point.
template <class PlainStepper>
class SubSteppingStepper : public Stepper {
 public:
  void Reset(double time, const State& state) override {
    t1_ = time;
    x1_ = state;
    x0_ = state;
    rate0_ = state;
    rate1_ = state;
    rates_known_ = false;
    plain_.adjust_size(state);
  }

  const State& state() const override { return x1_; }

  void StateAt(double time, State& state) override {
    plain_.do_step(system_, x0_, t0_, state, time - t0_);
  }

  void InterpolatedStateAt(double time, State& state,
                           const std::vector<StateSpan>& spans) override {
    if (!hermite_) return StateAt(time, state);
    if (!rates_known_) {
      system_(x0_, rate0_, t0_);
      system_(x1_, rate1_, t1_);
      rates_known_ = true;
    }
    // The cubic Hermite basis on s = (time - t0) / h.
    const double h = t1_ - t0_;
    const double s = (time - t0_) / h;
    const double h00 = (1 + 2 * s) * (1 - s) * (1 - s), h10 = s * (1 - s) * (1 - s);
    const double h01 = s * s * (3 - 2 * s), h11 = s * s * (s - 1);
    state.resize(x0_.size());
    for (const StateSpan& span : spans) {
      for (int i = span.offset; i < span.offset + span.size; ++i) {
        state[i] = h00 * x0_[i] + h10 * h * rate0_[i] + h01 * x1_[i] + h11 * h * rate1_[i];
      }
    }
  }

 protected:
  SubSteppingStepper(RightHandSide system, bool hermite) : system_(system), hermite_(hermite) {}

  // The next step starts where the last one ended.
  void BeginStep() {
    t0_ = t1_;
    x0_ = x1_;
    rates_known_ = false;
  }

  RightHandSide system_;
  PlainStepper plain_;
  double t0_ = 0, t1_ = 0;
  State x0_, x1_;

 private:
  bool hermite_;
  State rate0_, rate1_;  // x' at the step's ends, for the Hermite
  bool rates_known_ = false;
};

template <class PlainStepper>
class FixedStepper final : public SubSteppingStepper<PlainStepper> {
 public:
  // Euler's own sub-step is already linear in time (one derivative, at the step's start) and as
  // cheap as a Hermite; rk4 searches on the Hermite.
  FixedStepper(RightHandSide system, double start, double step, bool hermite)
      : SubSteppingStepper<PlainStepper>(system, hermite), grid_(start, step) {}

  bool steps_on_grid() const override { return true; }

  double Step(double limit) override {
    this->BeginStep();
    // The next grid point; a sliver left by an event just before a grid point joins the step.
    std::int64_t next = grid_.IndexAtOrBefore(this->t0_) + 1;
    double next_time = grid_.At(next);
    if (next_time - this->t0_ < 1e-6 * grid_.step()) next_time = grid_.At(++next);
    const double end = std::min(next_time, limit);
    this->plain_.do_step(this->system_, this->x0_, this->t0_, this->x1_, end - this->t0_);
    this->t1_ = end;
    return end;
  }

 private:
  TimeGrid grid_;
};

// What odeint's default error checker divides the error of element i by, so that a scaled error
// of 1 is what the controller accepts: atol + rtol (|x_i| + h |x'_i|) at the step's start.
void ScaleErrors(const State& error, const State& x, const State& rate, double step,
                 const SimulatorConfig& config, State& scaled) {
  scaled.resize(error.size());
  for (size_t i = 0; i < error.size(); ++i) {
    scaled[i] = std::abs(error[i]) /
                (config.atol + config.rtol * (std::abs(x[i]) + step * std::abs(rate[i])));
  }
}

// odeint's step adjuster, counting the trial steps the error control refuses: it is asked for a
// shorter step exactly when a trial step's error is too large (a step refused only for being
// longer than max_step is not counted, as its error was never estimated).
class CountingStepAdjuster : public odeint::default_step_adjuster<double, double> {
 public:
  CountingStepAdjuster(double max_step, long* rejected)
      : default_step_adjuster(max_step), rejected_(rejected) {}

  double decrease_step(double step, double error, int error_order) const {
    ++*rejected_;
    return default_step_adjuster::decrease_step(step, error, error_order);
  }

 private:
  long* rejected_;
};

// An odeint error-controlled stepper that counts its refused steps.
template <class ErrorStepper>
using Controlled = odeint::controlled_runge_kutta<
    ErrorStepper,
    odeint::default_error_checker<double, typename ErrorStepper::algebra_type,
                                  typename ErrorStepper::operations_type>,
    CountingStepAdjuster>;

using Dopri5Controlled = Controlled<odeint::runge_kutta_dopri5<State>>;

class Dopri5Stepper final : public Stepper {
 public:
  Dopri5Stepper(RightHandSide system, const SimulatorConfig& config)
      : system_(system),
        config_(config),
        dense_(Dopri5Controlled({config.atol, config.rtol}, {config.max_step, &rejected_steps_})),
        next_step_(config.step) {}

  void Reset(double time, const State& state) override {
    scratch_ = state;
    dense_.initialize(state, time, next_step_);
    if (!warmed_up_) {
      // odeint sizes the error-control temporaries on the first step; take one here and start
      // again, so that no step of the run itself allocates.
      warmed_up_ = true;
      try {
        dense_.do_step(system_);
      } catch (const odeint::step_adjustment_error&) {
        // The run's own first step reports it.
      }
      dense_.initialize(state, time, next_step_);
    }
  }

  double Step(double limit) override {
    return DenseStepUpTo(dense_, system_, limit, scratch_, next_step_);
  }

  const State& state() const override { return dense_.current_state(); }
  void StateAt(double time, State& state) override { dense_.calc_state(time, state); }

  bool ScaledErrors(State& scaled) override {
    const double start = dense_.previous_time();
    const double step = dense_.current_time() - start;
    const State& x = dense_.previous_state();
    for (State* v : {&rate_, &end_, &end_rate_, &error_}) v->resize(x.size());
    system_(x, rate_, start);
    plain_.do_step(system_, x, rate_, start, end_, end_rate_, step, error_);
    ScaleErrors(error_, x, rate_, step, config_, scaled);
    return true;
  }

 private:
  RightHandSide system_;
  SimulatorConfig config_;
  odeint::dense_output_runge_kutta<Dopri5Controlled> dense_;
  // For ScaledErrors only.
  odeint::runge_kutta_dopri5<State> plain_;
  State rate_, end_, end_rate_, error_;
  double next_step_;
  State scratch_;  // initialize() must not read the state it overwrites
  bool warmed_up_ = false;
};

using CashKarp54 = odeint::runge_kutta_cash_karp54<State>;

class CashKarpStepper final : public SubSteppingStepper<CashKarp54> {
 public:
  CashKarpStepper(RightHandSide system, const SimulatorConfig& config)
      : SubSteppingStepper(system, true),
        config_(config),
        controlled_({config.atol, config.rtol}, {config.max_step, &rejected_steps_}),
        next_step_(config.step) {}

  void Reset(double time, const State& state) override {
    SubSteppingStepper::Reset(time, state);
    // odeint sizes the controller's temporaries on its first step; sized here, no step allocates.
    controlled_.adjust_size(state);
  }

  double Step(double limit) override {
    BeginStep();
    const bool capped = t0_ + next_step_ > limit;
    double step = capped ? limit - t0_ : next_step_;
    double time = t0_;
    while (controlled_.try_step(system_, x1_, time, step) == odeint::fail) {
      if (step < MinimumStep(time)) throw StepSizeUnderflow{time, step};
    }
    // A step shortened to land on the limit says nothing about the natural step size.
    next_step_ = capped ? std::max(next_step_, step) : step;
    t1_ = time;
    return t1_;
  }

  bool ScaledErrors(State& scaled) override {
    const double step = t1_ - t0_;
    for (State* v : {&rate_, &end_, &error_}) v->resize(x0_.size());
    system_(x0_, rate_, t0_);
    plain_.do_step(system_, x0_, rate_, t0_, end_, step, error_);
    ScaleErrors(error_, x0_, rate_, step, config_, scaled);
    return true;
  }

 private:
  SimulatorConfig config_;
  State rate_, end_, error_;  // for ScaledErrors only
  Controlled<CashKarp54> controlled_;
  double next_step_;
};

}  // namespace

double MinimumStep(double time) { return TimeResolution(time, time); }

std::unique_ptr<Stepper> MakeStepper(const SimulatorConfig& config, RightHandSide system) {
  if (config.solver == "euler") {
    return std::make_unique<FixedStepper<odeint::euler<State>>>(system, config.start, config.step,
                                                                false);
  }
  if (config.solver == "rk4") {
    return std::make_unique<FixedStepper<odeint::runge_kutta4<State>>>(system, config.start,
                                                                       config.step, true);
  }
  if (config.solver == "dopri5") return std::make_unique<Dopri5Stepper>(system, config);
  if (config.solver == "cash_karp54") return std::make_unique<CashKarpStepper>(system, config);
  if (config.solver == "rosenbrock4") return MakeRosenbrock4Stepper(config, system);
  throw Error({},
              "unknown solver '" + config.solver + "' (solvers: " + JoinNames(SolverNames()) + ")");
}

}  // namespace blocksim
