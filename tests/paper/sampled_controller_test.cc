// The paper's Figure 4 loop with the controller sampled at 1, 5 and 20 kHz beside the continuous
// controller (diagrams/discrete/fig4_sampled.xml): as the sample time goes to zero the sampled
// loops' ITAE approaches the continuous loop's, for both observers. One test, so that the
// 10 s run at 20 kHz is made once.

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "tests/paper/paper_run.h"

namespace blocksim {
namespace {

using testing::RunPaperDiagram;

TEST(SampledController, ItaeApproachesTheContinuousLoopsAsTheSampleTimeShrinks) {
  const std::map<std::string, double>& indices = RunPaperDiagram("discrete/fig4_sampled").indices;
  const std::map<std::string, double>& paper = RunPaperDiagram("fig4_disturbance").indices;
  for (const std::string observer : {"leso", "nleso"}) {
    SCOPED_TRACE(observer);
    ASSERT_TRUE(indices.contains("itae_" + observer));
    const double continuous = indices.at("itae_" + observer);
    // The continuous loop is the paper's diagram's, on a finer step (the 20 kHz hits).
    EXPECT_NEAR(continuous / paper.at("itae_" + observer), 1, 1e-3);
    // |ITAE(sampled) - ITAE(continuous)| / ITAE(continuous), shrinking with the sample time.
    double previous = INFINITY;
    for (const std::string rate : {"1k", "5k", "20k"}) {
      ASSERT_TRUE(indices.contains("itae_" + observer + "_" + rate)) << rate;
      const double deviation =
          std::abs(indices.at("itae_" + observer + "_" + rate) - continuous) / continuous;
      EXPECT_LT(deviation, previous) << rate;
      previous = deviation;
    }
    EXPECT_LT(previous, 0.01);  // at 20 kHz
  }
}

}  // namespace
}  // namespace blocksim
