// The paper's published numbers (Section 6), with tolerances we can defend. A number we do not
// reproduce is not tested loosely: docs/reproduction.md explains the difference instead.

#include <gtest/gtest.h>

#include <cmath>

#include "tests/paper/paper_run.h"

namespace blocksim {
namespace {

using testing::RunPaperDiagram;

double RelativeDifference(double ours, double paper) {
  return std::abs(ours - paper) / std::abs(paper);
}

// The ITAEs depend on the reconstructed SOND (the paper does not give its equations), which
// moves them by up to about 12 %; within 10 % is what the reconstruction supports.
TEST(PaperNumbers, ItaeOfTheDisturbanceRunWithinTenPercent) {
  const auto& run = RunPaperDiagram("fig4_disturbance");
  EXPECT_LT(RelativeDifference(run.indices.at("itae_nleso"), 0.485433), 0.10);
  EXPECT_LT(RelativeDifference(run.indices.at("itae_leso"), 2.238968), 0.10);
}

// The LESO's peaks are set by its linear gains and the initial estimate error alone, early in
// the start-up, before the controller's details matter: within 5 %.
TEST(PaperNumbers, LesoPeaksOfXhat2AndXhat3WithinFivePercent) {
  const auto& run = RunPaperDiagram("fig3_leso_peaking");
  EXPECT_LT(RelativeDifference(run.Min("xhat2", 0, 0.5), -13.3), 0.05);
  EXPECT_LT(RelativeDifference(run.Min("xhat3", 0, 0.5), -139.6), 0.05);
}

// The NLESO's peaks: within 15 % (paper -0.026 and -3.27, read off its plots to two digits).
TEST(PaperNumbers, NlesoPeaksOfXhat1AndXhat2WithinFifteenPercent) {
  const auto& run = RunPaperDiagram("fig2_nleso_peaking");
  EXPECT_LT(RelativeDifference(run.Min("xhat1", 0, 0.5), -0.026), 0.15);
  EXPECT_LT(RelativeDifference(run.Min("xhat2", 0, 0.5), -3.27), 0.15);
}

// The NLESO's control peaks "to about 16.5 V": within 5 %.
TEST(PaperNumbers, NlesoControlPeakWithinFivePercent) {
  const auto& run = RunPaperDiagram("fig2_nleso_peaking");
  EXPECT_LT(RelativeDifference(run.Max("u", 0, 0.5), 16.5), 0.05);
}

// After the load step the LESO's control "overshoots to 9.3 volts": within 5 %.
TEST(PaperNumbers, LesoControlOvershootAfterTheLoadStepWithinFivePercent) {
  const auto& run = RunPaperDiagram("fig4_disturbance");
  EXPECT_LT(RelativeDifference(run.Max("u_leso", 5.0, 10.0), 9.3), 0.05);
}

// The indices are properties of the model, not of the step: halving rk4's step moves each ITAE
// by less than 0.1 %.
TEST(PaperNumbers, ItaeHasConvergedInTheStepSize) {
  const auto& run = RunPaperDiagram("fig4_disturbance");
  const auto halved = testing::RunPaperDiagramWith("fig4_disturbance", {.step = 5e-5});
  for (const char* index : {"itae_nleso", "itae_leso"}) {
    EXPECT_LT(RelativeDifference(halved.indices.at(index), run.indices.at(index)), 1e-3) << index;
  }
}

}  // namespace
}  // namespace blocksim
