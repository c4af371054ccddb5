#pragma once
// The solver behind a name: one Boost.Odeint stepper wrapped so the simulator can take a step up
// to a limit, ask for the state anywhere inside the last step (for event location and the
// output grid), and restart after a discontinuity. Internal to the simulator.
//
// This header holds standard-library types only: simulator_rosenbrock4.cc includes it and is
// compiled as C++17 (Boost 1.74's uBLAS does not build as C++20), and a header shared across the
// two standards must mean the same thing in both.

#include <boost/numeric/odeint/util/odeint_error.hpp>
#include <memory>
#include <vector>

#include "core/simulator_config.h"
#include "core/state_span.h"

namespace blocksim {

// Thrown by a stepper that cannot meet the tolerance with a representable step; the simulator
// turns it into a SimulationError naming the state that changes fastest.
struct StepSizeUnderflow {
  double time;
  double step;
};

// The right-hand side x' = f(t, x) of a whole model, as a plain function and its context.
struct RightHandSide {
  void* context;
  void (*evaluate)(void* context, const double* x, double* dxdt, double t);

  void Evaluate(const double* x, double* dxdt, double t) const { evaluate(context, x, dxdt, t); }
  void operator()(const std::vector<double>& x, std::vector<double>& dxdt, double t) const {
    evaluate(context, x.data(), dxdt.data(), t);
  }
};

class Stepper {
 public:
  virtual ~Stepper() = default;

  // Starts afresh at (time, state): after an event, a discrete update or a mode change, when
  // the right-hand side has changed and no earlier stage or error estimate may be reused.
  virtual void Reset(double time, const std::vector<double>& state) = 0;
  // Takes one step from the end of the previous one, ending at or before `limit`; returns the
  // step's end time. Throws StepSizeUnderflow.
  virtual double Step(double limit) = 0;
  // The state at the end of the last step.
  virtual const std::vector<double>& state() const = 0;
  // The state at `time` inside the last step, from the stepper's interpolant (dense output) or
  // a fresh sub-step from the step's start (fixed and controlled steppers).
  virtual void StateAt(double time, std::vector<double>& state) = 0;
  // A cheaper estimate of the same, for searching the step for a crossing: the dense output
  // where there is one, else a cubic Hermite through the step's ends and their derivatives,
  // computed for the elements in `spans` only (the others are left as they were, or set too).
  // The default is StateAt.
  virtual void InterpolatedStateAt(double time, std::vector<double>& state,
                                   const std::vector<StateSpan>& spans) {
    (void)spans;
    StateAt(time, state);
  }

  // For a step profile: the solver's error estimate of the last step, element by element, scaled
  // as its error control scales it (step_profile.h); false for a solver without one. Takes the
  // step again from its start, so it costs a step's derivative evaluations.
  virtual bool ScaledErrors(std::vector<double>& scaled) {
    (void)scaled;
    return false;
  }

  // Whether steps end on a fixed grid (and where a limit cuts them), whatever the state: then a
  // part of the model stepped alone takes the steps it takes in the whole model.
  virtual bool steps_on_grid() const { return false; }

  long rejected_steps() const { return rejected_steps_; }

 protected:
  long rejected_steps_ = 0;
};

// Below this a step no longer moves time meaningfully.
double MinimumStep(double time);

// One step of an odeint dense-output stepper, not past `limit`: a step that would pass it is
// restarted to end there, and `natural_step` keeps the step the error control had chosen, for
// after a restart. `scratch` holds the state meanwhile, since initialize() must not read the
// state it overwrites. Returns the step's end; throws StepSizeUnderflow.
template <class Dense, class System, class StateType>
double DenseStepUpTo(Dense& dense, System system, double limit, StateType& scratch,
                     double& natural_step) {
  const double time = dense.current_time();
  double step = dense.current_time_step();
  natural_step = step;
  if (time + step > limit) {
    scratch = dense.current_state();
    dense.initialize(scratch, time, limit - time);
    step = limit - time;
  }
  try {
    const auto [from, to] = dense.do_step(system);
    if (to - from < MinimumStep(from) && to < limit) throw StepSizeUnderflow{from, to - from};
    return to;
  } catch (const boost::numeric::odeint::step_adjustment_error&) {
    throw StepSizeUnderflow{time, step};
  }
}

// The stiff solver, built in its own translation unit (see simulator_rosenbrock4.cc).
std::unique_ptr<Stepper> MakeRosenbrock4Stepper(const SimulatorConfig& config,
                                                RightHandSide system);

// Throws Error naming the solver if `config` asks for one blocksim does not have.
std::unique_ptr<Stepper> MakeStepper(const SimulatorConfig& config, RightHandSide system);

}  // namespace blocksim
