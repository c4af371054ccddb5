#include "blocks/nonlinear/backlash.h"

#include <algorithm>

namespace blocksim {
namespace {

const ParameterTable<BacklashSettings>& Table() {
  using S = BacklashSettings;
  static const ParameterTable<S> table(
      "Backlash", {Field("deadband", &S::deadband, "", "the total play between input and output")
                       .Rule(NonNegative()),
                   Field("initial", &S::initial, "", "the output at the start")});
  return table;
}

struct BacklashWorkspace final : Workspace {
  explicit BacklashWorkspace(double initial) : initial(initial), output(initial) {}
  void Reset() override { output = initial; }
  double initial;
  double output;  // at the last major step
};

}  // namespace

Backlash::Backlash(const BacklashSettings& settings)
    : WorkspaceBlock(Table().block_type(), std::type_identity<BacklashWorkspace>{},
                     settings.initial),
      settings_(Table().Check(settings)) {
  u_ = DeclareInput("u");
  DeclareOutput("y", 1, "", Feedthrough::All());
}

BlockType Backlash::Describe() {
  return DescribeBlock<Backlash>(
      Table(), BlockCategory::kNonlinear,
      "Play in a gear train: y moves only once u has taken up the dead band.",
      "y = clamp(y_k, u - deadband/2, u + deadband/2), y_k the output at the last major step");
}

double Backlash::Engaged(const Context& context) const {
  const double u = context.input_value(u_);
  const double half = settings_.deadband / 2;
  return std::clamp(context.workspace<BacklashWorkspace>().output, u - half, u + half);
}

bool Backlash::AdvanceMajorStep(const Context& context) const {
  context.workspace<BacklashWorkspace>().output = Engaged(context);
  return false;  // y at this time is unchanged; it becomes the reference for the next step
}

void Backlash::CalcOutput(int, const Context& context, VectorRef output) const {
  output[0] = Engaged(context);
}

}  // namespace blocksim
