#pragma once
// The paper's Figure 4 run written by hand as one fused loop: the baseline the engine is measured
// against. Two closed loops (SOND, INLSEF, NLESO or LESO, the law of eq. (37), the +-12 V
// limiter, the PMDC motor with Coulomb friction), a step of T_ext = 2 N m at t = 5 s, 10 s of
// classical RK4 at h = 1e-4, and the diagram's eleven logged signals every 1 ms into a buffer
// sized up front.
//
// It is written from the paper's equations (Sections 5 and 6, eqs. (36)-(40), paper notes for
// SOND and INLSEF) and the values in models/*.xml, not from the blocks, so that agreeing with the
// diagram is evidence for both. Like the blocks, it holds each discontinuous choice over a step
// (the friction sign sgn(w) and the limiter's branch, taken at the step's start) so that RK4
// integrates a smooth right-hand side within a step; unlike the engine it does not cut a step at
// the point where the choice changes. It computes each loop's control once per evaluation and
// adds the stages as Odeint's rk4 does, so that it makes the engine's calls to libm, with the
// engine's arguments, and the ratio measures the engine rather than libm.

#include <array>
#include <vector>

namespace blocksim::bench {

struct FusedFigure4Result {
  double itae_nleso = 0;
  double itae_leso = 0;
  double isu_nleso = 0;  // of the limited voltage
  double isu_leso = 0;
  long steps = 0;
};

class FusedFigure4 {
 public:
  static constexpr int kLoggedSignals = 11;  // as diagrams/paper/fig4_disturbance.xml logs

  FusedFigure4();

  // One whole run from the initial state; allocates nothing.
  FusedFigure4Result Run();

  // Row-major, kLoggedSignals values per row: r, y_nleso, y_leso, u_nleso, u_leso, v_nleso,
  // v_leso, x3_nleso, x3_leso, xhat3_nleso, xhat3_leso (the diagram's column order).
  const std::vector<double>& log() const { return log_; }
  const std::vector<double>& log_times() const { return log_times_; }

 private:
  std::vector<double> log_;
  std::vector<double> log_times_;
};

}  // namespace blocksim::bench
