#include "blocks/adrc/discrete_sond.h"

namespace blocksim {
namespace {

const ParameterTable<DiscreteSondSettings>& Table() {
  static const ParameterTable<DiscreteSondSettings> table(
      "DiscreteSond", WithSampleTime(SondFields<DiscreteSondSettings>()));
  return table;
}

}  // namespace

DiscreteSond::DiscreteSond(const DiscreteSondSettings& settings)
    : Block(Table().block_type()),
      continuous_(Table().Check(settings), Table().block_type()),
      period_(settings.period) {
  reference_ = DeclareInput("r");
  tracked_ = DeclareOutput("z1", 1, "", Feedthrough::None());
  DeclareOutput("z2", 1, "", Feedthrough::None());
  DeclareDiscreteState(continuous_.continuous_initial_state(), settings.sample_time(),
                       {"z1", "z2"});
}

BlockType DiscreteSond::Describe() {
  return DescribeBlock<DiscreteSond>(
      Table(), BlockCategory::kAdrc,
      "the SOND tracking differentiator sampled every period: one forward-Euler step per hit",
      "z1[k] = z1[k-1] + T z2[k-1],  T = period\n"
      "z2[k] = z2[k-1] + T (-sigma^2 [a tanh(b (z1[k-1] - r[k]) / c) + (1 - a) (z1[k-1] - r[k])]"
      " - sigma z2[k-1])",
      {{"a", 0.97893}, {"b", 5.58718}, {"c", 8.38639}, {"sigma", 26.5}, {"period", 1e-3}});
}

void DiscreteSond::CalcOutput(int port, const Context& context, VectorRef output) const {
  output[0] = context.discrete_state()[port == tracked_ ? 0 : 1];
}

void DiscreteSond::CalcDiscreteUpdate(const Context& context, VectorRef next_state) const {
  const auto z = context.discrete_state();
  next_state[0] = z[0] + period_ * z[1];
  next_state[1] =
      z[1] + period_ * continuous_.Acceleration(z[0] - context.input_value(reference_), z[1]);
}

}  // namespace blocksim
