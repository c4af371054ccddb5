#pragma once
// DiscreteStateSpace: a linear time-invariant discrete-time system, stepped at the sample hits
// t_k = offset + k * period.
//
//   x[k+1] = A x[k] + B u[k],   y[k] = C x[k] + D u[k],   x[0] = x0
//
// with n states, m inputs and p outputs, the matrices given as for StateSpace (flat row-major
// lists; D = 0 for a zero matrix). y[k] is held from t_k until the next hit, and is C x0 before
// the first one.
//
// At a hit the block computes y[k] and x[k+1] together from x[k] and the input u(t_k), and keeps
// both as its discrete state (x[k+1], y[k]); its output is the held y[k] alone. So the output
// changes only at hits, whatever u does between them, and a nonzero D closes no algebraic loop.
// The engine gives every sampled block its inputs as they stand just before the hit (docs/
// engine.md), so a sampled block fed by another sampled at the same instant sees that block's
// previous output: each such link adds one sample of delay. Fed by continuous blocks, sources or
// static blocks, u(t_k) is the input's value at t_k.
//
// Ports: input u (width m, any unit) -> output y (width p, any unit; no feedthrough).

#include "blocks/discrete/sample_time_settings.h"
#include "blocks/math/state_space.h"
#include "core/block.h"
#include "core/block_type.h"

namespace blocksim {

struct DiscreteStateSpaceSettings : StateSpaceSettings, SampleTimeSettings {};

class DiscreteStateSpace : public Block {
 public:
  explicit DiscreteStateSpace(const DiscreteStateSpaceSettings& settings);
  static BlockType Describe();

  const StateSpaceMatrices& matrices() const { return matrices_; }

  void CalcOutput(int port, const Context& context, VectorRef output) const override;
  void CalcDiscreteUpdate(const Context& context, VectorRef next_state) const override;

 protected:
  // For realisations of other descriptions (DiscreteTransferFunction, DiscreteFilter,
  // UnitDelay), registered under `type`; x0 is as in StateSpaceSettings.
  DiscreteStateSpace(const std::string& type, StateSpaceMatrices matrices,
                     const Eigen::VectorXd& x0, SampleTime sample_time);

 private:
  StateSpaceMatrices matrices_;
  int n_;
  int u_;
};

}  // namespace blocksim
