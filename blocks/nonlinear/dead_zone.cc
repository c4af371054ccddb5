#include "blocks/nonlinear/dead_zone.h"

#include "blocks/nonlinear/band.h"
#include "core/base/numbers.h"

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
    : Block(Table().block_type()), settings_(Table().Check(settings)) {
  if (!(settings_.lower < settings_.upper)) {
    FailParameter(type(), "lower",
                  "must be below upper, got lower = " + FormatNumber(settings_.lower) +
                      " and upper = " + FormatNumber(settings_.upper));
  }
  u_ = DeclareInput("u", settings_.width);
  DeclareOutput("y", settings_.width, "", Feedthrough::All());
  DeclareZeroCrossings(2 * settings_.width);
}

BlockType DeadZone::Describe() {
  return DescribeBlock<DeadZone>(Table(), BlockCategory::kNonlinear,
                                 "Zero inside [lower, upper], the excess outside it.",
                                 "y = u - upper if u > upper, u - lower if u < lower, 0 otherwise");
}

void DeadZone::CalcOutput(int, const Context& context, VectorRef output) const {
  const ConstVectorRef u = context.input(u_);
  for (Eigen::Index i = 0; i < u.size(); ++i) {
    const int side = BandSide(context, i);
    output[i] = side > 0 ? u[i] - settings_.upper : side < 0 ? u[i] - settings_.lower : 0.0;
  }
}

void DeadZone::CalcZeroCrossings(const Context& context, VectorRef functions) const {
  CalcBandCrossings(context.input(u_), settings_.lower, settings_.upper, functions);
}

}  // namespace blocksim
