// The paper's Figure 4 loop with the adaptive dopri5 against the committed rk4 run (h = 1e-4):
// both ITAEs within 1e-3 relative, at rtol 1e-5 and atol 1e-6 (docs/performance.md gives the
// time ratio and the other tolerances measured).

#include <gtest/gtest.h>

#include <cmath>

#include "tests/paper/paper_run.h"

namespace blocksim {
namespace {

using testing::RunPaperDiagram;
using testing::RunPaperDiagramWith;

double RelativeDifference(double a, double b) { return std::abs(a - b) / std::abs(b); }

const testing::PaperRun& AdaptiveRun() {
  static const testing::PaperRun run =
      RunPaperDiagramWith("fig4_disturbance", {.solver = "dopri5", .rtol = 1e-5, .atol = 1e-6});
  return run;
}

TEST(AdaptiveFigure4, ItaesAgreeWithTheRk4Run) {
  const auto& rk4 = RunPaperDiagram("fig4_disturbance");
  for (const char* index : {"itae_nleso", "itae_leso"}) {
    EXPECT_LT(RelativeDifference(AdaptiveRun().indices.at(index), rk4.indices.at(index)), 1e-3)
        << index;
  }
}

// Both motors start at rest with static friction holding them until the voltage's torque
// exceeds Fc (about 0.03 s for the NLESO loop): the speed is exactly 0 until then, whichever the
// solver, since the stuck motor's w' is 0 exactly.
TEST(AdaptiveFigure4, MotorsStickAtTheStartWithEverySolver) {
  for (const testing::PaperRun* run : {&RunPaperDiagram("fig4_disturbance"), &AdaptiveRun()}) {
    const std::vector<double> y = run->Signal("y_nleso");
    ASSERT_GT(run->times().size(), 30u);
    for (size_t row = 0; run->times()[row] <= 0.025; ++row) EXPECT_EQ(y[row], 0.0) << row;
    EXPECT_GT(run->Max("y_nleso", 0.03, 0.04), 0.0);
  }
}

}  // namespace
}  // namespace blocksim
