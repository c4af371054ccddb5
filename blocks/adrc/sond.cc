#include "blocks/adrc/sond.h"

#include <cmath>

namespace blocksim {
namespace {

const ParameterTable<SondSettings>& Table() {
  using S = SondSettings;
  static const ParameterTable<S> table(
      "Sond", {Field("a", &S::a, "", "weight of the tanh term against the linear term, 0..1")
                   .Rule(InRange(0, 1))
                   .Required(),
               Field("b", &S::b, "", "slope factor inside tanh").Rule(Positive()).Required(),
               Field("c", &S::c, "", "error scale inside tanh").Rule(Positive()).Required(),
               Field("sigma", &S::sigma, "1/s", "speed factor: larger tracks faster")
                   .Rule(Positive())
                   .Required(),
               InitialStateField<S>()});
  return table;
}

}  // namespace

Sond::Sond(const SondSettings& settings)
    : TrackingDifferentiator(Table().block_type(), Table().Check(settings).z0),
      settings_(settings) {}

double Sond::Acceleration(double error, double z2) const {
  const SondSettings& s = settings_;
  return -s.sigma * s.sigma * (s.a * std::tanh(s.b * error / s.c) + (1 - s.a) * error) -
         s.sigma * z2;
}

BlockType Sond::Describe() {
  return DescribeBlock<Sond>(
      Table(), BlockCategory::kAdrc,
      "second-order nonlinear tracking differentiator: z1 follows r, z2 = z1' (a reconstruction)",
      "z1' = z2\n"
      "z2' = -sigma^2 [a tanh(b (z1 - r) / c) + (1 - a) (z1 - r)] - sigma z2",
      {{"a", 0.97893}, {"b", 5.58718}, {"c", 8.38639}, {"sigma", 26.5}});
}

}  // namespace blocksim
