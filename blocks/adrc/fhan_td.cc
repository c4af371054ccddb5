#include "blocks/adrc/fhan_td.h"

#include "blocks/adrc/fhan.h"
#include "blocks/parameter_rules.h"

namespace blocksim {
namespace {

constexpr ParameterRules kRules("FhanTd");

FhanTdSettings FromParameters(const Parameters& p) {
  return {p.GetNumber("r0"), p.GetNumber("h0"), p.GetVector("z0")};
}

}  // namespace

FhanTd::FhanTd(const FhanTdSettings& s)
    : TrackingDifferentiator(kRules, s.z0),
      r0_(kRules.Positive("r0", s.r0)),
      h0_(kRules.Positive("h0", s.h0)) {}

FhanTd::FhanTd(const Parameters& parameters)
    : FhanTd(FromParameters(BlockRegistry::Complete(Describe(), parameters))) {}

double FhanTd::Acceleration(double error, double z2) const { return Fhan(error, z2, r0_, h0_); }

BlockType FhanTd::Describe() {
  const FhanTdSettings d;
  return {"FhanTd",
          "adrc",
          "Han's time-optimal tracking differentiator: z1 follows r, z2 = z1'",
          "z1' = z2\n"
          "z2' = fhan(z1 - r, z2, r0, h0)\n"
          "fhan(x1, x2, r, h): d = r h^2, a0 = h x2, y = x1 + a0,\n"
          "  a = a0 + y if |y| <= d, else a0 + sgn(y) (sqrt(d (d + 8 |y|)) - d) / 2,\n"
          "  fhan = -r a / d if |a| <= d, else -r sgn(a)",
          {Number("r0", d.r0, "1/s^2", "acceleration bound (speed factor), per unit of r"),
           Number("h0", d.h0, "s", "filter factor: width of the linear zone near the target"),
           InitialStateSpec()},
          [](const Parameters& p) { return std::make_unique<FhanTd>(p); }};
}

}  // namespace blocksim
