#include "blocks/sources/ramp.h"

namespace blocksim {
namespace {

const ParameterTable<RampSettings>& Table() {
  using S = RampSettings;
  static const ParameterTable<S> table(
      "Ramp", {Field("start", &S::start, "s", "the time the ramp starts"),
               Field("slope", &S::slope, "1/s", "the rate of rise, in output units per second"),
               Field("initial", &S::initial, "", "the output before the start")});
  return table;
}

}  // namespace

Ramp::Ramp(const RampSettings& settings)
    : Block(Table().block_type()), settings_(Table().Check(settings)) {
  DeclareOutput("y", 1, "", Feedthrough::None());
  DeclareZeroCrossings(1);
}

BlockType Ramp::Describe() {
  return DescribeBlock<Ramp>(
      Table(), BlockCategory::kSources,
      "Holds its initial output until a start time, then rises with a constant slope.",
      "y = initial for t < start, initial + slope * (t - start) for t >= start");
}

void Ramp::CalcOutput(int, const Context& context, VectorRef output) const {
  const RampSettings& s = settings_;
  output[0] = context.mode(0) < 0 ? s.initial : s.initial + s.slope * (context.time() - s.start);
}

void Ramp::CalcZeroCrossings(const Context& context, VectorRef functions) const {
  functions[0] = context.time() - settings_.start;
}

double Ramp::NextTimeEvent(double time) const {
  return time < settings_.start ? settings_.start : kNever;
}

}  // namespace blocksim
