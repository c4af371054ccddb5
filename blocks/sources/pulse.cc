#include "blocks/sources/pulse.h"

#include <algorithm>
#include <cmath>

namespace blocksim {
namespace {

const ParameterTable<PulseSettings>& Table() {
  using S = PulseSettings;
  static const ParameterTable<S> table(
      "Pulse",
      {Field("amplitude", &S::amplitude, "", "the height of a pulse above the bias"),
       Field("bias", &S::bias, "", "y between pulses"),
       Field("period", &S::period, "s", "the time from one rising edge to the next")
           .Rule(Positive()),
       Field("duty", &S::duty, "", "the fraction of the period spent high, between 0 and 1")
           .Rule({[](double v) { return v > 0 && v < 1; }, {}, "must be between 0 and 1"}),
       Field("delay", &S::delay, "s", "the time of the first rising edge")});
  return table;
}

// The number of edges passed at the last major step; -1 before the first.
struct PulseWorkspace final : Workspace {
  void Reset() override { edges = -1; }
  long edges = -1;
};

}  // namespace

Pulse::Pulse(const PulseSettings& settings)
    : WorkspaceBlock(Table().block_type(), std::type_identity<PulseWorkspace>{}),
      settings_(Table().Check(settings)) {
  DeclareOutput("y", 1, "", Feedthrough::None());
}

BlockType Pulse::Describe() {
  return DescribeBlock<Pulse>(
      Table(), BlockCategory::kSources, "A rectangular wave; a square wave at duty 0.5.",
      "y = amplitude + bias from delay + k period for duty * period, bias otherwise (k >= 0)");
}

double Pulse::Edge(long j) const {
  const double rise = settings_.delay + static_cast<double>(j / 2) * settings_.period;
  return j % 2 == 0 ? rise : rise + settings_.duty * settings_.period;
}

long Pulse::EdgesUntil(double time) const {
  if (!(time >= settings_.delay)) return 0;  // also for -inf, which the engine asks about
  // A guess from the phase, corrected with the very formula NextTimeEvent returns, so that a
  // major step put on an edge counts it.
  long j = std::max(
      0L, 2 * static_cast<long>(std::floor((time - settings_.delay) / settings_.period)) - 2);
  while (j > 0 && Edge(j - 1) > time) --j;
  while (Edge(j) <= time) ++j;
  return j;
}

double Pulse::NextTimeEvent(double time) const { return Edge(EdgesUntil(time)); }

bool Pulse::AdvanceMajorStep(const Context& context) const {
  auto& pulse = context.workspace<PulseWorkspace>();
  const long edges = EdgesUntil(context.time());
  const bool changed = edges % 2 != pulse.edges % 2;
  pulse.edges = edges;
  return changed;
}

void Pulse::CalcOutput(int, const Context& context, VectorRef output) const {
  const long held = context.workspace<PulseWorkspace>().edges;
  const long edges = held < 0 ? EdgesUntil(context.time()) : held;
  output[0] = settings_.bias + (edges % 2 == 1 ? settings_.amplitude : 0.0);
}

}  // namespace blocksim
