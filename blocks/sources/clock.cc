#include "blocks/sources/clock.h"

namespace blocksim {
namespace {

constexpr char kType[] = "Clock";

}  // namespace

Clock::Clock() : Block(kType) { DeclareOutput("y", 1, "s", Feedthrough::None()); }

Clock::Clock(const Parameters&) : Clock() {}

BlockType Clock::Describe() {
  return {kType,
          "sources",
          "The simulation time.",
          "y = t",
          {},
          [](const Parameters& p) { return std::make_unique<Clock>(p); }};
}

void Clock::CalcOutput(int, const Context& context, VectorRef output) const {
  output[0] = context.time();
}

}  // namespace blocksim
