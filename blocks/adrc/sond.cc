#include "blocks/adrc/sond.h"

#include <cmath>

namespace blocksim {
namespace {

const ParameterTable<SondSettings>& Table() {
  static const ParameterTable<SondSettings> table("Sond", SondFields<SondSettings>());
  return table;
}

}  // namespace

Sond::Sond(const SondSettings& settings) : Sond(settings, Table().block_type()) {}

Sond::Sond(const SondSettings& settings, const std::string& block_type)
    : TrackingDifferentiator(block_type, Table().Check(settings).z0), settings_(settings) {}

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
