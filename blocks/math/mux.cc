#include "blocks/math/mux.h"

#include <numeric>

#include "blocks/parameter_checks.h"

namespace blocksim {
namespace {

constexpr char kType[] = "Mux";

}  // namespace

Mux::Mux(std::vector<int> widths) : Block(kType) {
  widths = CheckWidths(kType, std::move(widths), "widths");
  for (size_t i = 0; i < widths.size(); ++i) DeclareInput("u" + std::to_string(i + 1), widths[i]);
  DeclareOutput("y", std::accumulate(widths.begin(), widths.end(), 0), "", Feedthrough::All());
}

Mux::Mux(const Parameters& parameters)
    : Mux(ToIntegers(kType, parameters.GetVector("widths"), "widths")) {}

BlockType Mux::Describe() {
  return {kType,
          "math",
          "Stacks its inputs u1, u2, ... into one vector.",
          "y = [u1; u2; ...; un]",
          {Vector("widths", std::vector<double>{1, 1}, "", "the width of each input, in order")},
          [](const Parameters& p) { return std::make_unique<Mux>(p); }};
}

void Mux::CalcOutput(int, const Context& context, VectorRef output) const {
  Eigen::Index offset = 0;
  for (int i = 0; i < num_inputs(); ++i) {
    const ConstVectorRef u = context.input(i);
    output.segment(offset, u.size()) = u;
    offset += u.size();
  }
}

}  // namespace blocksim
