#include "blocks/math/demux.h"

#include "blocks/parameter_checks.h"

namespace blocksim {
namespace {

const ParameterTable<DemuxSettings>& Table() {
  static const ParameterTable<DemuxSettings> table(
      "Demux", {Field("widths", &DemuxSettings::widths, "", "the width of each output, in order")
                    .Structural()});
  return table;
}

}  // namespace

Demux::Demux(const DemuxSettings& settings) : Block(Table().block_type()) {
  const std::vector<int> widths =
      CheckWidths(type(), ToIntegers(type(), Table().Check(settings).widths, "widths"), "widths");
  int offset = 0;
  for (size_t i = 0; i < widths.size(); ++i) {
    offsets_.push_back(offset);
    offset += widths[i];
    DeclareOutput("y" + std::to_string(i + 1), widths[i], "", Feedthrough::All());
  }
  u_ = DeclareInput("u", offset);
}

BlockType Demux::Describe() {
  return DescribeBlock<Demux>(Table(), BlockCategory::kMath,
                              "Splits its input into consecutive pieces y1, y2, ...",
                              "[y1; y2; ...; yn] = u");
}

void Demux::CalcOutput(int port, const Context& context, VectorRef output) const {
  output = context.input(u_).segment(offsets_[port], output.size());
}

}  // namespace blocksim
