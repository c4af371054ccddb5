#include "blocks/nonlinear/saturation.h"

#include "blocks/nonlinear/band.h"
#include "core/base/numbers.h"
#include "core/parameter_rule.h"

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
    output[i] = side > 0 ? settings_.upper : side < 0 ? settings_.lower : u[i];
  }
}

void Saturation::CalcZeroCrossings(const Context& context, VectorRef functions) const {
  CalcBandCrossings(context.input(u_), settings_.lower, settings_.upper, functions);
}

}  // namespace blocksim
