#include "blocks/adrc/leso.h"

#include <cmath>

namespace blocksim {
namespace {

const ParameterTable<LesoSettings>& Table() {
  static const ParameterTable<LesoSettings> table("Leso", EsoFields<LesoSettings>(Leso::kGainRule));
  return table;
}

}  // namespace

Leso::Leso(const LesoSettings& settings) : Leso(settings, Table().block_type()) {}

Leso::Leso(const LesoSettings& settings, const std::string& block_type)
    : ExtendedStateObserver(block_type, Table().Check(settings), &Leso::BandwidthGain) {}

double Leso::BandwidthGain(int n, int i, double w0) { return Binomial(n + 1, i) * std::pow(w0, i); }

void Leso::Injection(double e, VectorRef injection) const { injection = beta() * e; }

BlockType Leso::Describe() {
  return DescribeBlock<Leso>(
      Table(), BlockCategory::kAdrc,
      "linear extended state observer of order n: estimates y, its derivatives and the "
      "generalized disturbance",
      "xhat_i' = xhat_{i+1} + beta_i (y - xhat1),  i < n   (4)\n"
      "xhat_n' = xhat_{n+1} + b0 u + beta_n (y - xhat1)\n"
      "xhat_{n+1}' = beta_{n+1} (y - xhat1)\n"
      "beta_i = C(n+1, i) w0^i unless given: all error poles at -w0",
      {{"w0", 35.0}, {"b0", 1.75512}});
}

}  // namespace blocksim
