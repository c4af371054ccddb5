// The paper's noisy two-loop run (every ADRC block, the limiter, Coulomb friction with its zero
// crossings, sampled noise, the output grid) allocates nothing once set up.

#include <gtest/gtest.h>

#include "blocks/standard_blocks.h"
#include "core/loader/diagram_loader.h"
#include "core/simulator.h"
#include "tests/core/allocation_counter.h"
#include "tests/support/source_tree.h"

namespace blocksim {
namespace {

TEST(PaperAllocations, NoneDuringTheNoisyDisturbanceRun) {
  LoadedFile file =
      LoadDiagram(test_support::SourceDir() + "/diagrams/paper/fig5_noise.xml", StandardBlocks());
  file.loaded.config.stop = 6.0;  // past the load step at 5 s
  CompiledModel model = CompileLoaded(std::move(file.diagram), file.loaded);
  Simulator simulator(model, file.loaded.config, file.loaded.logs);
  const long before = testing::AllocationCount();
  const RunStats stats = simulator.Run();
  EXPECT_EQ(testing::AllocationCount() - before, 0);
  EXPECT_GT(stats.events, 0);
  EXPECT_EQ(simulator.log().rows(), 6001u);
}

}  // namespace
}  // namespace blocksim
