#include "blocks/nonlinear/saturation.h"

namespace blocksim {
namespace {

const ParameterTable<SaturationSettings>& Table() {
  using S = SaturationSettings;
  static const ParameterTable<S> table(
      "Saturation",
      {Field("lower", &S::lower, "", "the lower limit, below upper (may be -inf)").Rule(NotNan()),
       Field("upper", &S::upper, "", "the upper limit, above lower (may be inf)").Rule(NotNan()),
       Field("width", &S::width, "", "the width of u and y").Rule(PortWidth())});
  return table;
}

}  // namespace

Saturation::Saturation(const SaturationSettings& settings)
    : BandBlock(Table().block_type(), Table().Check(settings).lower, settings.upper,
                settings.width) {}

BlockType Saturation::Describe() {
  return DescribeBlock<Saturation>(
      Table(), BlockCategory::kNonlinear,
      "The limiter: clips its input to [lower, upper] (e.g. a +-12 V drive limit).",
      "y = upper if u > upper, lower if u < lower, u otherwise");
}

void Saturation::CalcOutput(int, const Context& context, VectorRef output) const {
  const ConstVectorRef u = context.input(u_);
  for (Eigen::Index i = 0; i < u.size(); ++i) {
    const int side = BandSide(context, i);
    output[i] = side > 0 ? upper_ : side < 0 ? lower_ : u[i];
  }
}

}  // namespace blocksim
