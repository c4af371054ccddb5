#include "blocks/sources/step.h"

namespace blocksim {
namespace {

constexpr char kType[] = "Step";

}  // namespace

Step::Step(double time, double before, double after)
    : Block(kType), time_(time), before_(before), after_(after) {
  DeclareOutput("y", 1, "", Feedthrough::None());
  DeclareZeroCrossings(1);
}

Step::Step(const Parameters& parameters)
    : Step(parameters.GetNumber("time"), parameters.GetNumber("before"),
           parameters.GetNumber("after")) {}

BlockType Step::Describe() {
  return {kType,
          "sources",
          "Switches from one level to another at a given time.",
          "y = before for t < time, after for t >= time",
          {Number("time", 1.0, "s", "the switch time"),
           Number("before", 0.0, "", "the output before the switch"),
           Number("after", 1.0, "", "the output from the switch on")},
          [](const Parameters& p) { return std::make_unique<Step>(p); }};
}

void Step::CalcOutput(int, const Context& context, VectorRef output) const {
  output[0] = context.mode(0) < 0 ? before_ : after_;
}

void Step::CalcZeroCrossings(const Context& context, VectorRef functions) const {
  functions[0] = context.time() - time_;
}

double Step::NextTimeEvent(double time) const { return time < time_ ? time_ : kNever; }

}  // namespace blocksim
