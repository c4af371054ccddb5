#include "blocks/math/transport_delay.h"

#include <algorithm>
#include <cmath>
#include <deque>

#include "core/base/numbers.h"

namespace blocksim {
namespace {

const ParameterTable<TransportDelaySettings>& Table() {
  using S = TransportDelaySettings;
  static const ParameterTable<S> table(
      "TransportDelay",
      {Field("delay", &S::delay, "s", "the delay").Rule(Positive()),
       Field("initial", &S::initial, "", "y until the input at the start has come through"),
       Field("max_delay", &S::max_delay, "s",
             "the history kept and the bound of input d, at least delay; 0 for delay")
           .Rule(NonNegative()),
       Field("delay_from", &S::delay_from, "",
             "parameter (the delay above) or input (input d, clipped to [0, max_delay])")
           .Rule(OneOf({"parameter", "input"}))
           .Structural()});
  return table;
}

struct Sample {
  double time;
  double value;
};

struct DelayWorkspace final : Workspace {
  void Reset() override {
    history.clear();
    start = NAN;
  }
  std::deque<Sample> history;  // in time order
  double start = NAN;          // the time of the first major step
};

}  // namespace

TransportDelay::TransportDelay(const TransportDelaySettings& settings)
    : WorkspaceBlock(Table().block_type(), std::type_identity<DelayWorkspace>{}),
      settings_(Table().Check(settings)) {
  if (settings_.max_delay == 0) settings_.max_delay = settings_.delay;
  if (settings_.max_delay < settings_.delay) {
    FailParameter(type(), "max_delay",
                  "must be at least delay, got max_delay = " + FormatNumber(settings_.max_delay) +
                      " and delay = " + FormatNumber(settings_.delay));
  }
  u_ = DeclareInput("u");
  if (settings_.delay_from == "input") d_ = DeclareInput("d", 1, "s");
  DeclareOutput("y", 1, "", d_ < 0 ? Feedthrough::None() : Feedthrough::Of({d_}));
  DeclareZeroCrossings(1);
}

BlockType TransportDelay::Describe() {
  return DescribeBlock<TransportDelay>(
      Table(), BlockCategory::kMath,
      "Its input delayed by a fixed time or by a second input, from a history interpolated "
      "linearly.",
      "y(t) = u(t - delay), initial before the start's input has come through; "
      "delay = clip(d(t), 0, max_delay) with delay_from = input");
}

bool TransportDelay::AdvanceMajorStep(const Context& context) const {
  auto& workspace = context.workspace<DelayWorkspace>();
  std::deque<Sample>& history = workspace.history;
  const double now = context.time();
  if (std::isnan(workspace.start)) workspace.start = now;
  if (!history.empty() && history.back().time >= now) history.pop_back();
  history.push_back({now, context.input_value(u_)});
  // Keep one pair at or before the oldest time still to be read, for the interpolation.
  while (history.size() > 2 && history[1].time <= now - settings_.max_delay) history.pop_front();
  return false;  // y reads times before now, which this step did not change
}

void TransportDelay::CalcOutput(int, const Context& context, VectorRef output) const {
  const std::deque<Sample>& history = context.workspace<DelayWorkspace>().history;
  if (context.mode(0) < 0 || history.empty()) {
    output[0] = settings_.initial;
    return;
  }
  const double past = std::max(context.time() - Delay(context), history.front().time);
  if (past >= history.back().time) {
    output[0] = history.back().value;
    return;
  }
  const auto after = std::upper_bound(history.begin(), history.end(), past,
                                      [](double t, const Sample& s) { return t < s.time; });
  const Sample& a = *(after - 1);
  const Sample& b = *after;
  output[0] = a.value + (past - a.time) / (b.time - a.time) * (b.value - a.value);
}

void TransportDelay::CalcZeroCrossings(const Context& context, VectorRef functions) const {
  const double start = context.workspace<DelayWorkspace>().start;
  // Before the first major step the start is the time being evaluated.
  functions[0] = -Delay(context) + (std::isnan(start) ? 0 : context.time() - start);
}

double TransportDelay::Delay(const Context& context) const {
  if (d_ < 0) return settings_.delay;
  return std::clamp(context.input_value(d_), 0.0, settings_.max_delay);
}

}  // namespace blocksim
