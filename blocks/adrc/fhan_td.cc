#include "blocks/adrc/fhan_td.h"

#include "blocks/adrc/fhan.h"

namespace blocksim {
namespace {

const ParameterTable<FhanTdSettings>& Table() {
  using S = FhanTdSettings;
  static const ParameterTable<S> table(
      "FhanTd", {Field("r0", &S::r0, "1/s^2", "acceleration bound (speed factor), per unit of r")
                     .Rule(Positive())
                     .Required(),
                 Field("h0", &S::h0, "s", "filter factor: width of the linear zone near the target")
                     .Rule(Positive())
                     .Required(),
                 InitialStateField<S>()});
  return table;
}

}  // namespace

FhanTd::FhanTd(const FhanTdSettings& settings)
    : TrackingDifferentiator(Table().block_type(), Table().Check(settings).z0),
      settings_(settings) {}

double FhanTd::Acceleration(double error, double z2) const {
  return Fhan(error, z2, settings_.r0, settings_.h0);
}

BlockType FhanTd::Describe() {
  return DescribeBlock<FhanTd>(
      Table(), BlockCategory::kAdrc,
      "Han's time-optimal tracking differentiator: z1 follows r, z2 = z1'",
      "z1' = z2\n"
      "z2' = fhan(z1 - r, z2, r0, h0)\n"
      "fhan(x1, x2, r, h): d = r h^2, a0 = h x2, y = x1 + a0,\n"
      "  a = a0 + y if |y| <= d, else a0 + sgn(y) (sqrt(d (d + 8 |y|)) - d) / 2,\n"
      "  fhan = -r a / d if |a| <= d, else -r sgn(a)",
      {{"r0", 100.0}, {"h0", 0.01}});
}

}  // namespace blocksim
