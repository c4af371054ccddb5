#include "blocks/adrc/discrete_leso.h"

namespace blocksim {
namespace {

const ParameterTable<DiscreteLesoSettings>& Table() {
  static const ParameterTable<DiscreteLesoSettings> table(
      "DiscreteLeso", WithSampleTime(EsoFields<DiscreteLesoSettings>(Leso::kGainRule)));
  return table;
}

}  // namespace

DiscreteLeso::DiscreteLeso(const DiscreteLesoSettings& settings)
    : DiscreteEso(std::make_unique<Leso>(Table().Check(settings), Table().block_type()), 1,
                  settings.sample_time()) {}

BlockType DiscreteLeso::Describe() {
  return DescribeBlock<DiscreteLeso>(
      Table(), BlockCategory::kAdrc,
      "the linear ESO of order n sampled every period: current estimator of its ZOH "
      "discretisation",
      "xbar[k] = Ad xhat[k-1] + Bd u[k-1]   (Ad = exp(A T), Bd: ZOH, T = period)\n"
      "xhat[k] = xbar[k] + L (y[k] - xbar_1[k])\n"
      "eig((I - L C) Ad) = exp(s_i T), s_i the Leso's error poles (all -w0 unless beta given)",
      {{"w0", 35.0}, {"b0", 1.75512}, {"period", 1e-3}});
}

}  // namespace blocksim
