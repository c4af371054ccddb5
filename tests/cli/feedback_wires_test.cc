// Which wires `blocksim draw` routes back as the returning half of a loop.

#include "apps/feedback_wires.h"

#include <gtest/gtest.h>

#include "blocks/math/gain.h"
#include "blocks/standard_blocks.h"
#include "core/loader/diagram_loader.h"
#include "tests/cli/cli_fixture.h"

namespace blocksim {
namespace {

TEST(DrawFeedbackWiresTest, TheMeasurementsReturningFromEachDriveCloseTheLoops) {
  const LoadedFile file = LoadDiagram(
      test_support::SourceDir() + "/diagrams/paper/fig4_disturbance.xml", StandardBlocks());
  const std::vector<bool> feedback = FeedbackWires(file.diagram);
  const auto& connections = file.diagram.connections();
  ASSERT_EQ(feedback.size(), connections.size());
  std::vector<std::string> returning;
  for (size_t i = 0; i < connections.size(); ++i) {
    if (feedback[i]) returning.push_back(connections[i].from + " -> " + connections[i].to);
  }
  EXPECT_EQ(returning,
            (std::vector<std::string>{
                "nleso_drive.y_measured -> nleso.y", "nleso_drive.v_applied -> nleso.u_applied",
                "leso_drive.y_measured -> leso.y", "leso_drive.v_applied -> leso.u_applied"}));
  // Inside the models signals only flow forward.
  for (const auto& entry : file.diagram.blocks()) {
    if (!entry.subsystem) continue;
    const std::vector<bool> inside = FeedbackWires(*entry.subsystem);
    EXPECT_EQ(std::count(inside.begin(), inside.end(), true), 0) << entry.name;
  }
}

TEST(DrawFeedbackWiresTest, ALoopNoSourceReachesIsOpenedOnce) {
  Diagram ring("ring");
  ring.Add<Gain>("a", GainSettings{});
  ring.Add<Gain>("b", GainSettings{});
  ring.Connect("a.y", "b.u");
  ring.Connect("b.y", "a.u");
  EXPECT_EQ(FeedbackWires(ring), (std::vector<bool>{false, true}));
}

TEST(DrawFeedbackWiresTest, AnInportAndAnOutportOfOneNameAreNoLoop) {
  Diagram model("pass");
  model.AddInport("x");
  model.AddOutport("x");
  model.Add<Gain>("gain", GainSettings{.k = 2});
  model.Connect("x", "gain.u");
  model.Connect("gain.y", "x");
  EXPECT_EQ(FeedbackWires(model), (std::vector<bool>{false, false}));
}

}  // namespace
}  // namespace blocksim
