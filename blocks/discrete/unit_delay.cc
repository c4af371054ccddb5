#include "blocks/discrete/unit_delay.h"

#include "blocks/parameter_checks.h"

namespace blocksim {
namespace {

const ParameterTable<UnitDelaySettings>& Table() {
  using S = UnitDelaySettings;
  static const ParameterTable<S> table(
      "UnitDelay",
      WithSampleTime<S>(
          {Field("x0", &S::x0, "", "the output before the first sample arrives: one value, or n"),
           Field("width", &S::width, "", "the width of u and y").Rule(PortWidth())}));
  return table;
}

StateSpaceMatrices Delay(int width) {
  return {Eigen::MatrixXd::Zero(width, width), Eigen::MatrixXd::Identity(width, width),
          Eigen::MatrixXd::Identity(width, width), Eigen::MatrixXd::Zero(width, width)};
}

}  // namespace

UnitDelay::UnitDelay(const UnitDelaySettings& settings)
    : DiscreteStateSpace(Table().block_type(), Delay(Table().Check(settings).width),
                         CheckNonEmpty(Table().block_type(), ToEigen(settings.x0), "x0"),
                         settings.sample_time()) {}

BlockType UnitDelay::Describe() {
  return DescribeBlock<UnitDelay>(Table(), BlockCategory::kDiscrete,
                                  "Delays its input by one sample period.",
                                  "y[k] = u[k-1] at t_k = offset + k * period; y[0] = x0");
}

}  // namespace blocksim
