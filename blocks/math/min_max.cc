#include "blocks/math/min_max.h"

namespace blocksim {
namespace {

const ParameterTable<MinMaxSettings>& Table() {
  using S = MinMaxSettings;
  static const ParameterTable<S> table(
      "MinMax",
      {Field("function", &S::function, "", "\"min\" or \"max\"").Rule(OneOf({"min", "max"})),
       Field("inputs", &S::inputs, "", "the number of inputs (1: over the elements of u)")
           .Rule(PortCount()),
       Field("width", &S::width, "", "the width of every input").Rule(PortWidth())});
  return table;
}

}  // namespace

MinMax::MinMax(const MinMaxSettings& settings) : Block(Table().block_type()) {
  Table().Check(settings);
  max_ = settings.function == "max";
  for (int k = 1; k <= settings.inputs; ++k) {
    u_.push_back(DeclareInput("u" + std::to_string(k), settings.width));
  }
  const bool over_elements = settings.inputs == 1;
  candidates_ = over_elements ? settings.width : settings.inputs;
  const int outputs = over_elements ? 1 : settings.width;
  DeclareOutput("y", outputs, "", Feedthrough::All());
  DeclareZeroCrossings(outputs * candidates_ * (candidates_ - 1) / 2);
}

BlockType MinMax::Describe() {
  return DescribeBlock<MinMax>(
      Table(), BlockCategory::kMath, "The smallest or largest of its inputs.",
      "y = min or max over the elements of u (one input), or element by element over the inputs");
}

double MinMax::Candidate(const Context& context, int i, int a) const {
  return u_.size() == 1 ? context.input(u_[0])[a] : context.input(u_[a])[i];
}

void MinMax::CalcOutput(int, const Context& context, VectorRef output) const {
  const int pairs = candidates_ * (candidates_ - 1) / 2;
  for (int i = 0; i < output.size(); ++i) {
    // mode(a, b) is the held sign of c_a - c_b; for max, a beats b where it is +1.
    const double wins = max_ ? 1.0 : -1.0;
    int winner = 0;
    for (int a = 0; a < candidates_; ++a) {
      bool beaten = false;
      int pair = i * pairs;
      for (int p = 0; p < candidates_; ++p) {
        for (int q = p + 1; q < candidates_; ++q, ++pair) {
          if (p == a && context.mode(pair) == -wins) beaten = true;
          if (q == a && context.mode(pair) == wins) beaten = true;
        }
      }
      if (!beaten) {
        winner = a;
        break;
      }
    }
    output[i] = Candidate(context, i, winner);
  }
}

void MinMax::CalcZeroCrossings(const Context& context, VectorRef functions) const {
  int pair = 0;
  const int outputs = u_.size() == 1 ? 1 : context.input(u_[0]).size();
  for (int i = 0; i < outputs; ++i) {
    for (int p = 0; p < candidates_; ++p) {
      for (int q = p + 1; q < candidates_; ++q) {
        functions[pair++] = Candidate(context, i, p) - Candidate(context, i, q);
      }
    }
  }
}

}  // namespace blocksim
