#pragma once
// StateSpace: a linear time-invariant system in state-space form.
//
//   dx/dt = A x + B u,   y = C x + D u,   x(0) = x0
//
// with n states, m inputs and p outputs: A is n x n, B n x m, C p x n, D p x m. The output has
// feedthrough from u only when D has a nonzero entry, so a strictly proper system closes a
// feedback loop without forming an algebraic loop.
//
// As parameters, the matrices are flat row-major lists: n comes from A (n * n elements), then
// m from B (n * m) and p from C (p * n); D has p * m elements, or is 0 for a zero matrix.
//
// Ports: input u (width m, any unit) -> output y (width p, any unit).

#include <string>

#include "core/block.h"
#include "core/block_registry.h"

namespace blocksim {

struct StateSpaceMatrices {
  Eigen::MatrixXd a;
  Eigen::MatrixXd b;
  Eigen::MatrixXd c;
  Eigen::MatrixXd d;
};

class StateSpace : public Block {
 public:
  // x0 holds n values, or one for every state; empty starts from the origin.
  explicit StateSpace(StateSpaceMatrices matrices, const Eigen::VectorXd& x0 = {});
  // From parameters completed with their defaults (BlockRegistry::Make does that).
  explicit StateSpace(const Parameters& parameters);
  static BlockType Describe();

  const StateSpaceMatrices& matrices() const { return matrices_; }

  void CalcOutput(int port, const Context& context, VectorRef output) const override;
  void CalcDerivatives(const Context& context, VectorRef derivatives) const override;

 protected:
  // For realisations of other descriptions (TransferFunction), registered under `type`.
  StateSpace(const std::string& type, StateSpaceMatrices matrices, const Eigen::VectorXd& x0);

 private:
  StateSpaceMatrices matrices_;
  bool feedthrough_;
};

}  // namespace blocksim
