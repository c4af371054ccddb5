#include "blocks/nonlinear/dead_zone.h"

namespace blocksim {
namespace {

const ParameterTable<DeadZoneSettings>& Table() {
  using S = DeadZoneSettings;
  static const ParameterTable<S> table(
      "DeadZone", {Field("lower", &S::lower, "", "the lower edge of the dead zone, below upper"),
                   Field("upper", &S::upper, "", "the upper edge of the dead zone, above lower"),
                   Field("width", &S::width, "", "the width of u and y").Rule(PortWidth())});
  return table;
}

}  // namespace

DeadZone::DeadZone(const DeadZoneSettings& settings)
    : BandBlock(Table().block_type(), Table().Check(settings).lower, settings.upper,
                settings.width) {}

BlockType DeadZone::Describe() {
  return DescribeBlock<DeadZone>(Table(), BlockCategory::kNonlinear,
                                 "Zero inside [lower, upper], the excess outside it.",
                                 "y = u - upper if u > upper, u - lower if u < lower, 0 otherwise");
}

void DeadZone::CalcOutput(int, const Context& context, VectorRef output) const {
  const ConstVectorRef u = context.input(u_);
  for (Eigen::Index i = 0; i < u.size(); ++i) {
    const int side = BandSide(context, i);
    output[i] = side > 0 ? u[i] - upper_ : side < 0 ? u[i] - lower_ : 0.0;
  }
}

}  // namespace blocksim
