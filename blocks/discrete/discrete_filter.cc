#include "blocks/discrete/discrete_filter.h"

#include "blocks/discrete/discrete_transfer_function.h"

namespace blocksim {
namespace {

const ParameterTable<DiscreteFilterSettings>& Table() {
  using S = DiscreteFilterSettings;
  static const ParameterTable<S> table(
      "DiscreteFilter",
      WithSampleTime<S>(
          {Field("numerator", &S::numerator, "", "numerator coefficients b_0, b_1, ... of z^-i")
               .Required(),
           Field("denominator", &S::denominator, "",
                 "denominator coefficients a_0, a_1, ... of z^-i; a_0 nonzero; 1 for FIR"),
           Field("width", &S::width, "", "the width of u and y, filtered element by element")
               .Rule(PortWidth())}));
  return table;
}

// The realisation of one element repeated on the diagonal, one copy per element.
StateSpaceMatrices PerElement(const StateSpaceMatrices& one, int width) {
  const Eigen::Index n = one.a.rows();
  StateSpaceMatrices m{
      Eigen::MatrixXd::Zero(n * width, n * width), Eigen::MatrixXd::Zero(n * width, width),
      Eigen::MatrixXd::Zero(width, n * width), Eigen::MatrixXd::Zero(width, width)};
  for (Eigen::Index j = 0; j < width; ++j) {
    m.a.block(j * n, j * n, n, n) = one.a;
    m.b.block(j * n, j, n, 1) = one.b;
    m.c.block(j, j * n, 1, n) = one.c;
    m.d(j, j) = one.d(0, 0);
  }
  return m;
}

}  // namespace

DiscreteFilter::DiscreteFilter(const DiscreteFilterSettings& settings)
    : DiscreteStateSpace(Table().block_type(),
                         PerElement(DiscreteTransferFunction::DirectFormRealisation(
                                        Table().block_type(), Table().Check(settings).numerator,
                                        settings.denominator),
                                    settings.width),
                         {}, settings.sample_time()) {}

BlockType DiscreteFilter::Describe() {
  return DescribeBlock<DiscreteFilter>(
      Table(), BlockCategory::kDiscrete,
      "An FIR or IIR digital filter in powers of z^-1, element by element, from rest.",
      "a_0 y_j[k] = sum_i b_i u_j[k-i] - sum_(i>=1) a_i y_j[k-i] at t_k = offset + k * period",
      {{"numerator", std::vector<double>{0.5, 0.5}}});
}

}  // namespace blocksim
