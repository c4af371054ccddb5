#include "blocks/math/gain.h"

namespace blocksim {
namespace {

const ParameterTable<GainSettings>& Table() {
  static const ParameterTable<GainSettings> table(
      "Gain", {Field("k", &GainSettings::k, "", "the gain"),
               Field("width", &GainSettings::width, "", "the width of u and y").Rule(PortWidth())});
  return table;
}

}  // namespace

Gain::Gain(const GainSettings& settings)
    : Block(Table().block_type()),
      settings_(Table().Check(settings)),
      u_(DeclareInput("u", settings_.width)) {
  DeclareOutput("y", settings_.width, "", Feedthrough::All());
}

BlockType Gain::Describe() {
  return DescribeBlock<Gain>(Table(), BlockCategory::kMath, "Multiplies its input by a constant.",
                             "y = k * u");
}

void Gain::CalcOutput(int, const Context& context, VectorRef output) const {
  output = settings_.k * context.input(u_);
}

}  // namespace blocksim
