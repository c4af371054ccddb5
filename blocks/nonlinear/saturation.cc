#include "blocks/nonlinear/saturation.h"

#include "blocks/parameter_checks.h"
#include "core/base/numbers.h"

namespace blocksim {
namespace {

constexpr char kType[] = "Saturation";

}  // namespace

Saturation::Saturation(double lower, double upper, int width)
    : Block(kType), lower_(lower), upper_(upper) {
  if (!(lower < upper)) {
    FailParameter(kType, "lower",
                  "must be below upper, got lower = " + FormatNumber(lower) +
                      " and upper = " + FormatNumber(upper));
  }
  DeclareInput("u", CheckWidth(kType, width));
  DeclareOutput("y", width, "", Feedthrough::All());
  DeclareZeroCrossings(2 * width);
}

Saturation::Saturation(const Parameters& parameters)
    : Saturation(parameters.GetNumber("lower"), parameters.GetNumber("upper"),
                 parameters.GetInteger("width")) {}

BlockType Saturation::Describe() {
  return {kType,
          "nonlinear",
          "The limiter: clips its input to [lower, upper] (e.g. a +-12 V drive limit).",
          "y = upper if u > upper, lower if u < lower, u otherwise",
          {Number("lower", -1.0, "", "the lower limit, below upper (may be -inf)"),
           Number("upper", 1.0, "", "the upper limit, above lower (may be inf)"),
           Integer("width", 1, "the width of u and y")},
          [](const Parameters& p) { return std::make_unique<Saturation>(p); }};
}

void Saturation::CalcOutput(int, const Context& context, VectorRef output) const {
  const ConstVectorRef u = context.input(0);
  for (Eigen::Index i = 0; i < u.size(); ++i) {
    const int k = static_cast<int>(2 * i);
    output[i] = context.mode(k) > 0 ? upper_ : context.mode(k + 1) < 0 ? lower_ : u[i];
  }
}

void Saturation::CalcZeroCrossings(const Context& context, VectorRef functions) const {
  const ConstVectorRef u = context.input(0);
  for (Eigen::Index i = 0; i < u.size(); ++i) {
    functions[2 * i] = u[i] - upper_;
    functions[2 * i + 1] = u[i] - lower_;
  }
}

}  // namespace blocksim
