#include "blocks/sources/ramp.h"

namespace blocksim {
namespace {

constexpr char kType[] = "Ramp";

}  // namespace

Ramp::Ramp(double start, double slope, double initial)
    : Block(kType), start_(start), slope_(slope), initial_(initial) {
  DeclareOutput("y", 1, "", Feedthrough::None());
  DeclareZeroCrossings(1);
}

Ramp::Ramp(const Parameters& parameters)
    : Ramp(parameters.GetNumber("start"), parameters.GetNumber("slope"),
           parameters.GetNumber("initial")) {}

BlockType Ramp::Describe() {
  return {kType,
          "sources",
          "Holds its initial output until a start time, then rises with a constant slope.",
          "y = initial for t < start, initial + slope * (t - start) for t >= start",
          {Number("start", 0.0, "s", "the time the ramp starts"),
           Number("slope", 1.0, "1/s", "the rate of rise, in output units per second"),
           Number("initial", 0.0, "", "the output before the start")},
          [](const Parameters& p) { return std::make_unique<Ramp>(p); }};
}

void Ramp::CalcOutput(int, const Context& context, VectorRef output) const {
  output[0] = context.mode(0) < 0 ? initial_ : initial_ + slope_ * (context.time() - start_);
}

void Ramp::CalcZeroCrossings(const Context& context, VectorRef functions) const {
  functions[0] = context.time() - start_;
}

double Ramp::NextTimeEvent(double time) const { return time < start_ ? start_ : kNever; }

}  // namespace blocksim
