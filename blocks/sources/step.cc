#include "blocks/sources/step.h"

namespace blocksim {
namespace {

const ParameterTable<StepSettings>& Table() {
  using S = StepSettings;
  static const ParameterTable<S> table(
      "Step", {Field("time", &S::time, "s", "the switch time"),
               Field("before", &S::before, "", "the output before the switch"),
               Field("after", &S::after, "", "the output from the switch on")});
  return table;
}

}  // namespace

Step::Step(const StepSettings& settings)
    : Block(Table().block_type()), settings_(Table().Check(settings)) {
  DeclareOutput("y", 1, "", Feedthrough::None());
  DeclareZeroCrossings(1);
}

BlockType Step::Describe() {
  return DescribeBlock<Step>(Table(), BlockCategory::kSources,
                             "Switches from one level to another at a given time.",
                             "y = before for t < time, after for t >= time");
}

void Step::CalcOutput(int, const Context& context, VectorRef output) const {
  output[0] = context.mode(0) < 0 ? settings_.before : settings_.after;
}

void Step::CalcZeroCrossings(const Context& context, VectorRef functions) const {
  functions[0] = context.time() - settings_.time;
}

double Step::NextTimeEvent(double time) const {
  return time < settings_.time ? settings_.time : kNever;
}

}  // namespace blocksim
