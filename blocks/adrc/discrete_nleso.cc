#include "blocks/adrc/discrete_nleso.h"

namespace blocksim {
namespace {

const ParameterTable<DiscreteNlesoSettings>& Table() {
  static const ParameterTable<DiscreteNlesoSettings> table(
      "DiscreteNleso", WithSampleTime(NlesoFields<DiscreteNlesoSettings>()));
  return table;
}

}  // namespace

// The Nleso checks w0 > 0 before the linear gains w0 beta_i are formed.
DiscreteNleso::DiscreteNleso(const DiscreteNlesoSettings& settings)
    : DiscreteEso(std::make_unique<Nleso>(Table().Check(settings), Table().block_type()),
                  settings.w0, settings.sample_time()) {}

BlockType DiscreteNleso::Describe() {
  return DescribeBlock<DiscreteNleso>(
      Table(), BlockCategory::kAdrc,
      "the paper's nonlinear ESO sampled every period: the DiscreteLeso's prediction and gains "
      "with the Nleso's injection",
      "xbar[k] = Ad xhat[k-1] + Bd u[k-1]   (as DiscreteLeso)\n"
      "xhat_i[k] = xbar_i[k] + L_i c_i g(w0 e[k]) / w0,  e[k] = y[k] - xbar_1[k]\n"
      "g(x) = K_alpha |x|^alpha sgn(x) + K_beta |x|^beta x;  L: DiscreteLeso's for gains "
      "w0 beta_i",
      {{"w0", 35.0},
       {"b0", 1.75512},
       {"c", std::vector<double>{0.5, 0.125, 0.0625}},
       {"K_alpha", 0.99927},
       {"alpha", 0.301361},
       {"period", 1e-3}});
}

}  // namespace blocksim
