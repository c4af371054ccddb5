#include "blocks/sources/clock.h"

namespace blocksim {
namespace {

const ParameterTable<ClockSettings>& Table() {
  static const ParameterTable<ClockSettings> table("Clock", {});
  return table;
}

}  // namespace

Clock::Clock(const ClockSettings& settings) : Block(Table().block_type()) {
  Table().Check(settings);
  DeclareOutput("y", 1, "s", Feedthrough::None());
}

BlockType Clock::Describe() {
  return DescribeBlock<Clock>(Table(), BlockCategory::kSources, "The simulation time.", "y = t");
}

void Clock::CalcOutput(int, const Context& context, VectorRef output) const {
  output[0] = context.time();
}

}  // namespace blocksim
