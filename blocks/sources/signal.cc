#include "blocks/sources/signal.h"

namespace blocksim {
namespace {

const ParameterTable<SignalSettings>& Table() {
  using S = SignalSettings;
  static const ParameterTable<S> table(
      "Signal", {Field("times", &S::times, "s", "the times t_i, strictly increasing"),
                 Field("values", &S::values, "", "the values v_i, one per time"),
                 Field("method", &S::method, "", "\"linear\" between the times, or \"hold\"")
                     .Rule(OneOf({"linear", "hold"}))});
  return table;
}

}  // namespace

Signal::Signal(const SignalSettings& settings)
    : TimeTableSource(Table().block_type(), Table().Check(settings).method == "hold") {
  SetTable(settings.times, settings.values, 1, "times", "values");
}

BlockType Signal::Describe() {
  return DescribeBlock<Signal>(
      Table(), BlockCategory::kSources,
      "A source given by a table of times and values, piecewise linear or held.",
      "linear: y = v_i + (t - t_i) / (t_(i+1) - t_i) (v_(i+1) - v_i); hold: y = v_i for t_i <= "
      "t < t_(i+1); the end values beyond the ends");
}

}  // namespace blocksim
