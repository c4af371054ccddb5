#include "blocks/math/mux.h"

#include <numeric>

#include "blocks/parameter_checks.h"

namespace blocksim {
namespace {

const ParameterTable<MuxSettings>& Table() {
  static const ParameterTable<MuxSettings> table(
      "Mux", {Field("widths", &MuxSettings::widths, "", "the width of each input, in order")
                  .Structural()});
  return table;
}

}  // namespace

Mux::Mux(const MuxSettings& settings) : Block(Table().block_type()) {
  const std::vector<int> widths =
      CheckWidths(type(), ToIntegers(type(), Table().Check(settings).widths, "widths"), "widths");
  for (size_t i = 0; i < widths.size(); ++i) {
    inputs_.push_back(DeclareInput("u" + std::to_string(i + 1), widths[i]));
  }
  DeclareOutput("y", std::accumulate(widths.begin(), widths.end(), 0), "", Feedthrough::All());
}

BlockType Mux::Describe() {
  return DescribeBlock<Mux>(Table(), BlockCategory::kMath,
                            "Stacks its inputs u1, u2, ... into one vector.",
                            "y = [u1; u2; ...; un]");
}

void Mux::CalcOutput(int, const Context& context, VectorRef output) const {
  Eigen::Index offset = 0;
  for (const int input : inputs_) {
    const ConstVectorRef u = context.input(input);
    output.segment(offset, u.size()) = u;
    offset += u.size();
  }
}

}  // namespace blocksim
