#include "blocks/adrc/discrete_eso.h"

#include <unsupported/Eigen/MatrixFunctions>

namespace blocksim {
namespace {

// The coefficients c_1 .. c_N of det(z I - m) = z^N + c_1 z^(N-1) + ... + c_N, by the
// Faddeev-LeVerrier recursion (no eigenvalues: the bandwidth rule's poles are all equal).
Eigen::VectorXd CharacteristicPolynomial(const Eigen::MatrixXd& m) {
  const Eigen::Index n = m.rows();
  Eigen::VectorXd c(n);
  Eigen::MatrixXd mk = Eigen::MatrixXd::Identity(n, n);
  for (Eigen::Index k = 1; k <= n; ++k) {
    if (k > 1) mk = m * mk + c[k - 2] * Eigen::MatrixXd::Identity(n, n);
    c[k - 1] = -(m * mk).trace() / static_cast<double>(k);
  }
  return c;
}

double Factorial(int k) {
  double f = 1;
  for (int j = 2; j <= k; ++j) f *= j;
  return f;
}

}  // namespace

DiscreteEsoMatrices DiscreteEso::Discretise(int order, double b0, const Eigen::VectorXd& gains,
                                            double period) {
  const int size = order + 1;
  // In the scaled coordinates xhat_i T^(i-1): Ad has the entries 1 / (j-i)!, the continuous
  // error matrix times T is shift - (g_i T^i) e_1^T, and the gain is L_i T^(i-1).
  Eigen::MatrixXd scaled_ad = Eigen::MatrixXd::Zero(size, size);
  Eigen::MatrixXd scaled_error = Eigen::MatrixXd::Zero(size, size);
  for (int i = 0; i < size; ++i) {
    for (int j = i; j < size; ++j) scaled_ad(i, j) = 1 / Factorial(j - i);
    if (i + 1 < size) scaled_error(i, i + 1) = 1;
    scaled_error(i, 0) = -gains[i] * std::pow(period, i + 1);
  }
  // Ackermann: L = p(Ad) O^-1 e_N for the pair (Ad, H = C Ad), O = [H; H Ad; ...], with p the
  // characteristic polynomial of exp(error T). The poles lie near z = 1 (at 1 - w0 T for small
  // T), where the powers of z cancel, so p is taken in w = z - 1: p(Ad) = q(Ad - I) with q the
  // characteristic polynomial of exp(error T) - I, and Ad - I is nilpotent.
  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(size, size);
  const Eigen::VectorXd q = CharacteristicPolynomial(scaled_error.exp() - identity);
  const Eigen::MatrixXd nilpotent = scaled_ad - identity;
  Eigen::MatrixXd p_of_ad = identity;
  for (int k = 0; k < size; ++k) p_of_ad = p_of_ad * nilpotent + q[k] * identity;
  Eigen::MatrixXd observability(size, size);
  Eigen::RowVectorXd row = scaled_ad.row(0);
  for (int k = 0; k < size; ++k) {
    observability.row(k) = row;
    row = row * scaled_ad;
  }
  const Eigen::VectorXd scaled_l =
      p_of_ad * observability.partialPivLu().solve(Eigen::VectorXd::Unit(size, size - 1));

  DiscreteEsoMatrices m{Eigen::MatrixXd::Zero(size, size), Eigen::VectorXd::Zero(size),
                        Eigen::VectorXd(size)};
  for (int i = 0; i < size; ++i) {
    for (int j = i; j < size; ++j) m.ad(i, j) = std::pow(period, j - i) / Factorial(j - i);
    if (i < order) m.bd[i] = b0 * std::pow(period, order - i) / Factorial(order - i);
    m.l[i] = scaled_l[i] / std::pow(period, i);
  }
  return m;
}

DiscreteEso::DiscreteEso(std::unique_ptr<ExtendedStateObserver> continuous, double linear_scale,
                         SampleTime sample_time)
    : Block(continuous->type()), continuous_(std::move(continuous)) {
  const Eigen::VectorXd gains = linear_scale * continuous_->beta();
  matrices_ = Discretise(continuous_->order(), continuous_->b0(), gains, sample_time.period);
  correction_gain_ = matrices_.l.cwiseQuotient(gains);
  measurement_ = DeclareInput("y");
  control_ = DeclareInput("u");
  DeclareOutput("xhat", continuous_->order() + 1, "", Feedthrough::None());
  DeclareDiscreteState(continuous_->continuous_initial_state(), sample_time,
                       continuous_->continuous_state_names());
}

void DiscreteEso::CalcOutput(int, const Context& context, VectorRef output) const {
  output = context.discrete_state();
}

void DiscreteEso::CalcDiscreteUpdate(const Context& context, VectorRef next_state) const {
  const auto xhat = context.discrete_state();
  const double u = context.input_value(control_);
  const double predicted_y = matrices_.ad.row(0).dot(xhat) + matrices_.bd[0] * u;
  continuous_->Injection(context.input_value(measurement_) - predicted_y, next_state);
  next_state.array() *= correction_gain_.array();
  next_state.noalias() += matrices_.ad * xhat;
  next_state += matrices_.bd * u;
}

}  // namespace blocksim
