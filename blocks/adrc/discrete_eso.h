#pragma once
// The sampled form of an extended state observer of order n (extended_state_observer.h), as a
// drive's microcontroller runs it at the sample hits t_k = offset + k * period (T = period): the
// current-estimator form of the ZOH-discretised observer.
//
//   prediction   xbar[k] = Ad xhat[k-1] + Bd u[k-1]
//   correction   xhat[k] = xbar[k] + L_i h_i(e[k]) / g_i,   e[k] = y[k] - xbar_1[k]
//
// Ad = exp(A T) and Bd = int_0^T exp(A s) ds B are the exact (zero-order-hold) discretisation of
// the chain of integrators xhat_i' = xhat_(i+1), xhat_n' = xhat_(n+1) + b0 u, that is
//
//   Ad_ij = T^(j-i) / (j-i)!  (j >= i),   Bd_i = b0 T^(n+1-i) / (n+1-i)!  (i <= n),  Bd_(n+1) = 0,
//
// exact because u is held between hits (u[k-1] is the control applied over (t_(k-1), t_k)).
// g_i are the gains of the observer's linear counterpart (the Leso that the observer is near
// e = 0: beta_i for the Leso, w0 beta_i for the Nleso), so that h_i(e) / g_i is e for a linear
// observer. L is the current-estimator gain that places the eigenvalues of the error dynamics
// (I - L C) Ad at the continuous error poles mapped by z = exp(s T): the roots of
// s^(n+1) + g_1 s^n + ... + g_(n+1), all at z = exp(-w0 T) under the bandwidth rule. L follows
// from Ackermann's formula for the pair (Ad, C Ad), computed in the coordinates
// xhat_i T^(i-1), where every matrix depends on g_i T^i alone. For n = 2 and the bandwidth rule
// it is the closed form L = (1 - z0^3, 3/2 (1 - z0)^2 (1 + z0) / T, (1 - z0)^3 / T^2),
// z0 = exp(-w0 T). As T -> 0, L_i -> g_i T and the observer becomes the forward-Euler step of
// the continuous one. L_(n+1) comes from entries of exp(error T) of size (w0 T)^(n+1), so its
// relative rounding error grows like 1e-16 / (w0 T)^(n+1): 1e-8 for n = 2 at w0 T = 1.75e-3
// (the paper's observer at 20 kHz).
//
// xhat[-1] = x0: the initial estimate is taken to stand one period before the first hit. The
// estimate is held between hits. The observer reads u just before a hit: fed from the limiter
// after the controller, that is u[k-1], as the prediction needs.
//
// Ports: inputs y, u; output xhat (width n + 1) from the discrete state only.

#include <memory>

#include "blocks/adrc/extended_state_observer.h"
#include "core/block.h"

namespace blocksim {

// Ad, Bd and L above.
struct DiscreteEsoMatrices {
  Eigen::MatrixXd ad;
  Eigen::VectorXd bd;
  Eigen::VectorXd l;
};

class DiscreteEso : public Block {
 public:
  // For an observer of order n with input gain b0 and linear gains g_1 .. g_(n+1), sampled
  // every `period` seconds.
  static DiscreteEsoMatrices Discretise(int order, double b0, const Eigen::VectorXd& gains,
                                        double period);

  const DiscreteEsoMatrices& matrices() const { return matrices_; }

  void CalcOutput(int port, const Context& context, VectorRef output) const override;
  void CalcDiscreteUpdate(const Context& context, VectorRef next_state) const override;

 protected:
  // `continuous` is the observer being sampled, built under this block's type; its linear gains
  // are `linear_scale` times its gains beta_i.
  DiscreteEso(std::unique_ptr<ExtendedStateObserver> continuous, double linear_scale,
              SampleTime sample_time);

 private:
  std::unique_ptr<ExtendedStateObserver> continuous_;
  DiscreteEsoMatrices matrices_;
  Eigen::VectorXd correction_gain_;  // L_i / g_i
  int measurement_;
  int control_;
};

}  // namespace blocksim
