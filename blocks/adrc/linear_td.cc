#include "blocks/adrc/linear_td.h"

namespace blocksim {
namespace {

const ParameterTable<LinearTdSettings>& Table() {
  using S = LinearTdSettings;
  static const ParameterTable<S> table(
      "LinearTd",
      {Field("sigma", &S::sigma, "rad/s", "natural frequency").Rule(Positive()).Required(),
       Field("zeta", &S::zeta, "", "damping ratio (0.5: Sond's linear limit)")
           .Rule(Positive())
           .Required(),
       InitialStateField<S>()});
  return table;
}

}  // namespace

LinearTd::LinearTd(const LinearTdSettings& settings)
    : TrackingDifferentiator(Table().block_type(), Table().Check(settings).z0),
      settings_(settings) {}

double LinearTd::Acceleration(double error, double z2) const {
  const double sigma = settings_.sigma;
  return -sigma * sigma * error - 2 * settings_.zeta * sigma * z2;
}

BlockType LinearTd::Describe() {
  return DescribeBlock<LinearTd>(
      Table(), BlockCategory::kAdrc,
      "linear second-order tracking differentiator: z1 follows r, z2 = z1'",
      "z1' = z2\n"
      "z2' = -sigma^2 (z1 - r) - 2 zeta sigma z2",
      {{"sigma", 26.5}, {"zeta", 0.5}});
}

}  // namespace blocksim
