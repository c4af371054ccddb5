#include "blocks/nonlinear/relay.h"

#include "core/base/numbers.h"

namespace blocksim {
namespace {

const ParameterTable<RelaySettings>& Table() {
  using S = RelaySettings;
  static const ParameterTable<S> table(
      "Relay", {Field("on_point", &S::on_point, "", "u at or above which the relay switches on"),
                Field("off_point", &S::off_point, "",
                      "u at or below which it switches off; at most on_point"),
                Field("on_value", &S::on_value, "", "y when on"),
                Field("off_value", &S::off_value, "", "y when off")});
  return table;
}

struct RelayWorkspace final : Workspace {
  void Reset() override { on = false; }
  bool on = false;
};

}  // namespace

Relay::Relay(const RelaySettings& settings)
    : WorkspaceBlock(Table().block_type(), std::type_identity<RelayWorkspace>{}),
      settings_(Table().Check(settings)) {
  if (settings_.off_point > settings_.on_point) {
    FailParameter(type(), "off_point",
                  "must be at most on_point, got off_point = " + FormatNumber(settings_.off_point) +
                      " and on_point = " + FormatNumber(settings_.on_point));
  }
  u_ = DeclareInput("u");
  DeclareOutput("y", 1, "", Feedthrough::None());
  DeclareZeroCrossings(1);
}

BlockType Relay::Describe() {
  return DescribeBlock<Relay>(
      Table(), BlockCategory::kNonlinear, "A two-level switch with hysteresis.",
      "switches on when u >= on_point, off when u <= off_point; y = on_value or off_value");
}

bool Relay::AdvanceMajorStep(const Context& context) const {
  auto& relay = context.workspace<RelayWorkspace>();
  const double u = context.input_value(u_);
  const bool on = relay.on ? u > settings_.off_point : u >= settings_.on_point;
  const bool changed = on != relay.on;
  relay.on = on;
  return changed;
}

void Relay::CalcOutput(int, const Context& context, VectorRef output) const {
  output[0] = context.workspace<RelayWorkspace>().on ? settings_.on_value : settings_.off_value;
}

void Relay::CalcZeroCrossings(const Context& context, VectorRef functions) const {
  const bool on = context.workspace<RelayWorkspace>().on;
  functions[0] = context.input_value(u_) - (on ? settings_.off_point : settings_.on_point);
}

}  // namespace blocksim
