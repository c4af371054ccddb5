#pragma once
// Where a run's steps went, recorded by the simulator when asked (Simulator::EnableStepProfile):
// every accepted major step with its size, the trial steps the error control refused before it,
// and the state that limited it; every located event with the block whose function crossed.
// With the profile off the simulator records nothing and computes no error shares.
//
// The state that limited a step is the one with the largest scaled error in the solver's error
// estimate of the trial step the error control accepted, measured as the controller measures it:
//   |err_i| / (atol + rtol (|x_i| + h |x'_i|))       dopri5, cash_karp54 (odeint's default
//                                                     error checker, at the step's start)
//   |err_i| / (atol + rtol max(|x_i|, |x_i new|))     rosenbrock4 (its controller)
// Steps the solver cut short (at a sample hit, a time event, stop) count too; fixed-step solvers
// have no error estimate and report no limiting state.

#include <vector>

namespace blocksim {

struct ProfiledStep {
  double time = 0;          // the step's end
  double size = 0;          // its length: end - start
  int rejected = 0;         // trial steps refused before it was accepted
  int limiting_state = -1;  // continuous state index; -1 without an error estimate
};

struct ProfiledEvent {
  double time = 0;
  int block = -1;  // the leaf whose zero-crossing function crossed (the first, if several)
};

struct StepProfile {
  std::vector<ProfiledStep> steps;
  std::vector<ProfiledEvent> events;
};

}  // namespace blocksim
