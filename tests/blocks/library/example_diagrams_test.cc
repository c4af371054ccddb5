// The example diagrams of diagrams/examples, loaded and run as `blocksim run` runs them, against
// what their systems are known to do.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "blocks/standard_blocks.h"
#include "core/loader/diagram_loader.h"
#include "core/simulator.h"
#include "tests/support/source_tree.h"

namespace blocksim {
namespace {

SignalLog RunExample(const std::string& name) {
  const std::string path = test_support::SourceDir() + "/diagrams/examples/" + name + ".xml";
  LoadedFile file = LoadDiagram(path, StandardBlocks());
  CompiledModel model = CompileLoaded(std::move(file.diagram), file.loaded);
  Simulator simulator(model, file.loaded.config, file.loaded.logs);
  simulator.Run();
  return simulator.log();
}

TEST(ExampleDiagrams, VanDerPolReachesItsLimitCycle) {
  const SignalLog log = RunExample("van_der_pol");
  ASSERT_GT(log.rows(), 1000u);
  // Over the second half, |x1| peaks near 2 (2.02 at mu = 1.5) and x1 changes sign.
  double peak = 0, lowest = 0;
  for (size_t row = log.rows() / 2; row < log.rows(); ++row) {
    peak = std::max(peak, log.value(row, log.FindColumn("x1")));
    lowest = std::min(lowest, log.value(row, log.FindColumn("x1")));
  }
  EXPECT_NEAR(peak, 2.0, 0.05);
  EXPECT_NEAR(lowest, -2.0, 0.05);
}

TEST(ExampleDiagrams, LorenzStaysOnItsAttractor) {
  const SignalLog log = RunExample("lorenz");
  ASSERT_GT(log.rows(), 1000u);
  // The attractor at sigma = 10, rho = 28, beta = 8/3 lies within |x| < 20, |y| < 28 and
  // 0 < z < 50, and both wings are visited: x takes both signs after the transient.
  bool negative = false, positive = false;
  for (size_t row = log.rows() / 3; row < log.rows(); ++row) {
    const double x = log.value(row, log.FindColumn("x"));
    const double z = log.value(row, log.FindColumn("z"));
    EXPECT_LT(std::abs(x), 20);
    EXPECT_LT(std::abs(log.value(row, log.FindColumn("y"))), 28);
    EXPECT_GT(z, 0);
    EXPECT_LT(z, 50);
    negative = negative || x < -5;
    positive = positive || x > 5;
  }
  EXPECT_TRUE(negative && positive);
}

}  // namespace
}  // namespace blocksim
