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
#include <vector>

#include "core/block.h"
#include "core/block_type.h"

namespace blocksim {

// The matrices, row-major. A, B and C describe the system and have no defaults.
struct StateSpaceSettings {
  std::vector<double> A = {};
  std::vector<double> B = {};
  std::vector<double> C = {};
  std::vector<double> D = {0};   // p * m elements, or 0 for none
  std::vector<double> x0 = {0};  // n values, or one for every state; empty starts from the origin
};

struct StateSpaceMatrices {
  Eigen::MatrixXd a;
  Eigen::MatrixXd b;
  Eigen::MatrixXd c;
  Eigen::MatrixXd d;
};

// The fields of A, B, C, D and x0, for the table of a settings struct derived from
// StateSpaceSettings (StateSpace's and DiscreteStateSpace's).
template <class Settings>
std::vector<ParameterField<Settings>> StateSpaceFields() {
  using S = StateSpaceSettings;
  return {Field<Settings>("A", &S::A, "", "the n x n state matrix, row-major").Required(),
          Field<Settings>("B", &S::B, "", "the n x m input matrix, row-major").Required(),
          Field<Settings>("C", &S::C, "", "the p x n output matrix, row-major").Required(),
          Field<Settings>("D", &S::D, "", "the p x m feedthrough matrix, row-major; 0 for none"),
          Field<Settings>("x0", &S::x0, "",
                          "the initial state: one value for every state, or n values")};
}

// The matrices from their flat lists, whose sizes must agree; a disagreement is reported as a
// parameter of block type `type`.
StateSpaceMatrices MatricesFromSettings(const std::string& type,
                                        const StateSpaceSettings& settings);

class StateSpace : public Block {
 public:
  explicit StateSpace(const StateSpaceSettings& settings);
  static BlockType Describe();

  const StateSpaceMatrices& matrices() const { return matrices_; }

  void CalcOutput(int port, const Context& context, VectorRef output) const override;
  void CalcDerivatives(const Context& context, VectorRef derivatives) const override;

 protected:
  // For realisations of other descriptions (TransferFunction), registered under `type`; the
  // matrices' shapes must agree, and x0 is as in StateSpaceSettings.
  StateSpace(const std::string& type, StateSpaceMatrices matrices, const Eigen::VectorXd& x0);

 private:
  StateSpaceMatrices matrices_;
  bool feedthrough_;
  int u_;
};

}  // namespace blocksim
