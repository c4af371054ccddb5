#include "blocks/adrc/linear_td.h"

#include "blocks/parameter_rules.h"

namespace blocksim {
namespace {

constexpr ParameterRules kRules("LinearTd");

LinearTdSettings FromParameters(const Parameters& p) {
  return {p.GetNumber("sigma"), p.GetNumber("zeta"), p.GetVector("z0")};
}

}  // namespace

LinearTd::LinearTd(const LinearTdSettings& s)
    : TrackingDifferentiator(kRules, s.z0),
      sigma_(kRules.Positive("sigma", s.sigma)),
      zeta_(kRules.Positive("zeta", s.zeta)) {}

LinearTd::LinearTd(const Parameters& parameters)
    : LinearTd(FromParameters(BlockRegistry::Complete(Describe(), parameters))) {}

double LinearTd::Acceleration(double error, double z2) const {
  return -sigma_ * sigma_ * error - 2 * zeta_ * sigma_ * z2;
}

BlockType LinearTd::Describe() {
  const LinearTdSettings d;
  return {
      "LinearTd",
      "adrc",
      "linear second-order tracking differentiator: z1 follows r, z2 = z1'",
      "z1' = z2\n"
      "z2' = -sigma^2 (z1 - r) - 2 zeta sigma z2",
      {Number("sigma", d.sigma, "rad/s", "natural frequency"),
       Number("zeta", d.zeta, "", "damping ratio (0.5: Sond's linear limit)"), InitialStateSpec()},
      [](const Parameters& p) { return std::make_unique<LinearTd>(p); }};
}

}  // namespace blocksim
