#include "blocks/adrc/sond.h"

#include <cmath>

#include "blocks/parameter_rules.h"

namespace blocksim {
namespace {

constexpr ParameterRules kRules("Sond");

SondSettings FromParameters(const Parameters& p) {
  return {p.GetNumber("a"), p.GetNumber("b"), p.GetNumber("c"), p.GetNumber("sigma"),
          p.GetVector("z0")};
}

}  // namespace

Sond::Sond(const SondSettings& s)
    : TrackingDifferentiator(kRules, s.z0),
      a_(kRules.InRange("a", s.a, 0, 1)),
      b_(kRules.Positive("b", s.b)),
      c_(kRules.Positive("c", s.c)),
      sigma_(kRules.Positive("sigma", s.sigma)) {}

Sond::Sond(const Parameters& parameters)
    : Sond(FromParameters(BlockRegistry::Complete(Describe(), parameters))) {}

double Sond::Acceleration(double error, double z2) const {
  return -sigma_ * sigma_ * (a_ * std::tanh(b_ * error / c_) + (1 - a_) * error) - sigma_ * z2;
}

BlockType Sond::Describe() {
  const SondSettings d;
  return {
      "Sond",
      "adrc",
      "second-order nonlinear tracking differentiator: z1 follows r, z2 = z1' (a reconstruction)",
      "z1' = z2\n"
      "z2' = -sigma^2 [a tanh(b (z1 - r) / c) + (1 - a) (z1 - r)] - sigma z2",
      {Number("a", d.a, "", "weight of the tanh term against the linear term, 0..1"),
       Number("b", d.b, "", "slope factor inside tanh"),
       Number("c", d.c, "", "error scale inside tanh"),
       Number("sigma", d.sigma, "1/s", "speed factor: larger tracks faster"), InitialStateSpec()},
      [](const Parameters& p) { return std::make_unique<Sond>(p); }};
}

}  // namespace blocksim
