// The hand-fused Figure 4 loop that bench/ measures the engine against (bench/fused_figure4.h)
// computes the same run as the diagram: a baseline that solved another model would make the
// benchmark's ratio meaningless.

#include <gtest/gtest.h>

#include <cmath>

#include "bench/fused_figure4.h"
#include "tests/paper/paper_run.h"

namespace blocksim {
namespace {

using testing::RunPaperDiagram;

double RelativeDifference(double a, double b) { return std::abs(a - b) / std::abs(b); }

// Both are rk4 at h = 1e-4 on the same equations; they differ only in where a switch of the
// friction sign or of the limiter's branch happens: the engine cuts the step at the located
// crossing, the fused loop takes the new side from the next step on, a switch up to one step
// late, an error of the order of the step's own. So they must agree as closely as the run agrees
// with itself at half the step, which moves each ITAE by less than 0.1 %
// (PaperNumbers.ItaeHasConvergedInTheStepSize). Measured: 9e-5 (NLESO) and 2e-6 (LESO).
constexpr double kIndexTolerance = 1e-3;

TEST(FusedBaseline, IndicesMatchTheDiagram) {
  bench::FusedFigure4 fused;
  const bench::FusedFigure4Result result = fused.Run();
  const auto& run = RunPaperDiagram("fig4_disturbance");
  EXPECT_LT(RelativeDifference(result.itae_nleso, run.indices.at("itae_nleso")), kIndexTolerance);
  EXPECT_LT(RelativeDifference(result.itae_leso, run.indices.at("itae_leso")), kIndexTolerance);
  EXPECT_LT(RelativeDifference(result.isu_nleso, run.indices.at("isu_nleso")), kIndexTolerance);
  EXPECT_LT(RelativeDifference(result.isu_leso, run.indices.at("isu_leso")), kIndexTolerance);
  EXPECT_EQ(result.steps, 100000);
}

// The baseline logs what the diagram logs, on the same 1 ms grid: the same work, and the same
// trajectories (the speeds within 1 % of the reference step, 0.01 rad/s).
TEST(FusedBaseline, LogsTheDiagramsSignalsOnItsGrid) {
  bench::FusedFigure4 fused;
  fused.Run();
  const auto& run = RunPaperDiagram("fig4_disturbance");
  ASSERT_EQ(run.log.names().size(), static_cast<size_t>(bench::FusedFigure4::kLoggedSignals));
  ASSERT_EQ(fused.log_times().size(), run.times().size());
  double largest = 0;
  for (size_t row = 0; row < run.times().size(); ++row) {
    EXPECT_NEAR(fused.log_times()[row], run.times()[row], 1e-9);
    for (const int column : {run.log.FindColumn("y_nleso"), run.log.FindColumn("y_leso")}) {
      const double ours = fused.log()[row * bench::FusedFigure4::kLoggedSignals + column];
      largest = std::max(largest, std::abs(ours - run.log.value(row, column)));
    }
  }
  EXPECT_LT(largest, 0.01);
}

}  // namespace
}  // namespace blocksim
