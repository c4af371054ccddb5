#include "blocks/nonlinear/switch.h"

namespace blocksim {
namespace {

const ParameterTable<SwitchSettings>& Table() {
  using S = SwitchSettings;
  static const ParameterTable<S> table(
      "Switch", {Field("criterion", &S::criterion, "",
                       "when u1 passes: \">=\", \">\" (against threshold) "
                       "or \"!=0\"")
                     .Rule(OneOf({">=", ">", "!=0"})),
                 Field("threshold", &S::threshold, "", "the level u2 is compared with"),
                 Field("width", &S::width, "", "the width of u1, u3 and y").Rule(PortWidth())});
  return table;
}

}  // namespace

Switch::Switch(const SwitchSettings& settings)
    : Block(Table().block_type()), settings_(Table().Check(settings)) {
  u1_ = DeclareInput("u1", settings_.width);
  u2_ = DeclareInput("u2");
  u3_ = DeclareInput("u3", settings_.width);
  DeclareOutput("y", settings_.width, "", Feedthrough::All());
  DeclareZeroCrossings(1);
}

BlockType Switch::Describe() {
  return DescribeBlock<Switch>(
      Table(), BlockCategory::kNonlinear,
      "Passes u1 or u3 as the control u2 meets a criterion, switching at a located crossing.",
      "y = u1 if u2 >= threshold (or u2 > threshold, or u2 != 0), u3 otherwise");
}

void Switch::CalcOutput(int, const Context& context, VectorRef output) const {
  const double mode = context.mode(0);
  const bool first = settings_.criterion == ">="  ? mode >= 0
                     : settings_.criterion == ">" ? mode > 0
                                                  : mode != 0;
  output = context.input(first ? u1_ : u3_);
}

void Switch::CalcZeroCrossings(const Context& context, VectorRef functions) const {
  const double control = context.input_value(u2_);
  functions[0] = settings_.criterion == "!=0" ? control : control - settings_.threshold;
}

}  // namespace blocksim
