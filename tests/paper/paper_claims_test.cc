// The paper's qualitative claims (Section 6), which do not depend on our own numbers.

#include <gtest/gtest.h>

#include <cmath>

#include "tests/paper/paper_run.h"

namespace blocksim {
namespace {

using testing::RunPaperDiagram;

// The start-up transient, where the observers peak: the paper's peaking test.
constexpr double kStartup = 0.5;

TEST(PaperClaims, NlesoPeaksLessThanLesoInEveryEstimate) {
  const auto& nleso = RunPaperDiagram("fig2_nleso_peaking");
  const auto& leso = RunPaperDiagram("fig3_leso_peaking");
  // Paper: xhat1 peaks to -0.225 (LESO) against -0.026 (NLESO), a factor of 8.7; xhat2 to -13.3
  // against -3.27, a factor of 4.1. The factors hold within 25 % and 10 %.
  const double xhat1_factor = leso.Min("xhat1", 0, 1) / nleso.Min("xhat1", 0, 1);
  const double xhat2_factor = leso.Min("xhat2", 0, kStartup) / nleso.Min("xhat2", 0, kStartup);
  EXPECT_NEAR(xhat1_factor, 0.225 / 0.026, 0.25 * 0.225 / 0.026);
  EXPECT_NEAR(xhat2_factor, 13.3 / 3.27, 0.10 * 13.3 / 3.27);
  // xhat3: LESO to -139.6 while NLESO "did not peak": at least five times smaller here.
  EXPECT_LT(5 * std::abs(nleso.Min("xhat3", 0, kStartup)),
            std::abs(leso.Min("xhat3", 0, kStartup)));
}

TEST(PaperClaims, NlesoControlPeaksLessThanLeso) {
  const auto& nleso = RunPaperDiagram("fig2_nleso_peaking");
  const auto& leso = RunPaperDiagram("fig3_leso_peaking");
  // Paper: LESO's control spans -16 .. 26 V, NLESO's peaks at about 16.5 V, positive only.
  EXPECT_LT(nleso.Max("u", 0, kStartup), leso.Max("u", 0, kStartup));
  EXPECT_GT(nleso.Min("u", 0, kStartup), leso.Min("u", 0, kStartup));
  EXPECT_LT(leso.Min("u", 0, kStartup), -12.0);  // LESO's goes well below the limiter's range
}

TEST(PaperClaims, NlesoHasTheSmallerItaeUnderDisturbance) {
  const auto& run = RunPaperDiagram("fig4_disturbance");
  EXPECT_LT(run.indices.at("itae_nleso"), run.indices.at("itae_leso"));
}

TEST(PaperClaims, BothLoopsRejectTheLoadStep) {
  const auto& run = RunPaperDiagram("fig4_disturbance");
  for (const char* y : {"y_nleso", "y_leso"}) {
    // The 2 N m step at 5 s pulls the speed down first...
    EXPECT_LT(run.Min(y, 5.0, 6.0), 0.99) << y;
    // ...and the loop brings it back: |r - y| < 0.01 from t = 9 s on.
    EXPECT_LT(std::max(run.Max(y, 9.0, 10.0) - 1.0, 1.0 - run.Min(y, 9.0, 10.0)), 0.01) << y;
  }
}

TEST(PaperClaims, NlesoUndershootsMoreAtTheLoadStep) {
  // "EADRC-NLESO exhibits an undershoot larger than that of the EADRC-LESO" (Fig. 4).
  const auto& run = RunPaperDiagram("fig4_disturbance");
  EXPECT_LT(run.Min("y_nleso", 5.0, 6.0), run.Min("y_leso", 5.0, 6.0));
}

TEST(PaperClaims, NlesoFiltersMeasurementNoiseBetter) {
  const auto& run = RunPaperDiagram("fig5_noise");
  // Steady state after the load step: the true speed's RMS deviation from the reference.
  EXPECT_LT(run.RmsDeviation("y_nleso", 1.0, 7.0, 10.0),
            run.RmsDeviation("y_leso", 1.0, 7.0, 10.0));
}

TEST(PaperClaims, BothLoopsTrackTheReferenceWithPerturbedPlants) {
  const auto& run = RunPaperDiagram("fig6_uncertainty");
  for (const char* y : {"y_nleso_perturbed", "y_leso_perturbed"}) {
    EXPECT_NEAR(run.Signal(y).back(), 1.0, 0.01) << y;
  }
}

}  // namespace
}  // namespace blocksim
