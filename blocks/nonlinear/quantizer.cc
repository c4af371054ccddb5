#include "blocks/nonlinear/quantizer.h"

#include <cmath>
#include <vector>

namespace blocksim {
namespace {

const ParameterTable<QuantizerSettings>& Table() {
  using S = QuantizerSettings;
  static const ParameterTable<S> table(
      "Quantizer",
      {Field("quantum", &S::quantum, "", "the step between output levels").Rule(Positive()),
       Field("width", &S::width, "", "the width of u and y").Rule(PortWidth())});
  return table;
}

// The held level k of every element; NaN until the first major step sets it.
struct QuantizerWorkspace final : Workspace {
  explicit QuantizerWorkspace(int width) : level(width, NAN) {}
  void Reset() override { std::fill(level.begin(), level.end(), NAN); }
  std::vector<double> level;
};

}  // namespace

Quantizer::Quantizer(const QuantizerSettings& settings)
    : WorkspaceBlock(Table().block_type(), std::type_identity<QuantizerWorkspace>{},
                     settings.width),
      settings_(Table().Check(settings)) {
  u_ = DeclareInput("u", settings_.width);
  DeclareOutput("y", settings_.width, "", Feedthrough::All());
  DeclareZeroCrossings(2 * settings_.width);
}

BlockType Quantizer::Describe() {
  return DescribeBlock<Quantizer>(Table(), BlockCategory::kNonlinear,
                                  "Rounds its input to a multiple of the quantum.",
                                  "y = quantum * round(u / quantum)");
}

bool Quantizer::AdvanceMajorStep(const Context& context) const {
  std::vector<double>& level = context.workspace<QuantizerWorkspace>().level;
  const ConstVectorRef u = context.input(u_);
  bool changed = false;
  for (Eigen::Index i = 0; i < u.size(); ++i) {
    const double k = std::round(u[i] / settings_.quantum);
    changed = changed || k != level[i];
    level[i] = k;
  }
  return changed;
}

double Quantizer::HeldLevel(const Context& context, Eigen::Index i) const {
  const double level = context.workspace<QuantizerWorkspace>().level[i];
  // Before the first major step no level is held yet; the input's own is the answer.
  return std::isnan(level) ? std::round(context.input(u_)[i] / settings_.quantum) : level;
}

void Quantizer::CalcOutput(int, const Context& context, VectorRef output) const {
  for (Eigen::Index i = 0; i < output.size(); ++i) {
    output[i] = settings_.quantum * HeldLevel(context, i);
  }
}

void Quantizer::CalcZeroCrossings(const Context& context, VectorRef functions) const {
  const ConstVectorRef u = context.input(u_);
  for (Eigen::Index i = 0; i < u.size(); ++i) {
    const double k = HeldLevel(context, i);
    functions[2 * i] = u[i] - settings_.quantum * (k + 0.5);
    functions[2 * i + 1] = u[i] - settings_.quantum * (k - 0.5);
  }
}

}  // namespace blocksim
