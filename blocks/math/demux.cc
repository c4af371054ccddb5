#include "blocks/math/demux.h"

#include "blocks/parameter_checks.h"

namespace blocksim {
namespace {

constexpr char kType[] = "Demux";

}  // namespace

Demux::Demux(std::vector<int> widths) : Block(kType) {
  widths = CheckWidths(kType, std::move(widths), "widths");
  int offset = 0;
  for (size_t i = 0; i < widths.size(); ++i) {
    offsets_.push_back(offset);
    offset += widths[i];
    DeclareOutput("y" + std::to_string(i + 1), widths[i], "", Feedthrough::All());
  }
  DeclareInput("u", offset);
}

Demux::Demux(const Parameters& parameters)
    : Demux(ToIntegers(kType, parameters.GetVector("widths"), "widths")) {}

BlockType Demux::Describe() {
  return {kType,
          "math",
          "Splits its input into consecutive pieces y1, y2, ...",
          "[y1; y2; ...; yn] = u",
          {Vector("widths", std::vector<double>{1, 1}, "", "the width of each output, in order")},
          [](const Parameters& p) { return std::make_unique<Demux>(p); }};
}

void Demux::CalcOutput(int port, const Context& context, VectorRef output) const {
  output = context.input(0).segment(offsets_[port], output.size());
}

}  // namespace blocksim
