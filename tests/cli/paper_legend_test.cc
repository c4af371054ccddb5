// Where "best" puts the legends of the paper's figures, checked on the figure a run draws:
// Fig. 6(b)'s curves start at 0 in the lower left corner and rise within 0.2 s, so a legend
// there hides the start of both.

#include <gtest/gtest.h>

#include "apps/figure_builder.h"
#include "apps/prepared_diagram.h"
#include "blocks/standard_blocks.h"
#include "renderer/font.h"
#include "renderer/geometry.h"
#include "renderer/layout.h"
#include "renderer/panel_layout.h"
#include "renderer/render.h"
#include "tests/support/source_tree.h"

namespace blocksim {
namespace {

TEST(PaperLegend, FigureSixBLeavesTheStartOfBothCurvesInSight) {
  PreparedDiagram fig6(test_support::SourceDir() + "/diagrams/paper/fig6_uncertainty.xml",
                       StandardBlocks(), {});
  fig6.simulator().Run();
  const renderer::Font font(renderer::DefaultFontPath());
  const renderer::FigureLayout layout = renderer::LayoutFigure(
      BuildFigure(fig6.loaded().figures.at(0), fig6.simulator().log()), font);
  const renderer::AxesLayout& b = layout.axes.at(1);
  ASSERT_TRUE(b.legend);
  const renderer::Rect box = b.legend->box;
  // The legend hides no drawn point, nor the first second of either plant's speed.
  EXPECT_EQ(renderer::DataCovered(box, b.main), 0);
  const SignalLog& log = fig6.simulator().log();
  for (const char* name : {"y_nleso", "y_nleso_perturbed"}) {
    const size_t column = static_cast<size_t>(log.FindColumn(name));
    for (size_t row = 0; row < log.rows() && log.times()[row] <= 1; ++row) {
      const renderer::Point point{b.main.x.ToPixel(log.times()[row]),
                                  b.main.y.ToPixel(log.value(row, column))};
      ASSERT_FALSE(box.Contains(point)) << name << " at t = " << log.times()[row];
    }
  }
  // Nor does it lie on the inset or on the rectangle the inset zooms.
  ASSERT_EQ(b.insets.size(), 1u);
  EXPECT_EQ(renderer::OverlapArea(box, b.insets[0].backdrop), 0);
  EXPECT_EQ(renderer::OverlapArea(box, b.insets[0].source), 0);
  for (const auto& [from, to] : b.insets[0].connectors) {
    EXPECT_FALSE(renderer::SegmentIntersectsRect(from, to, box));
  }
}

}  // namespace
}  // namespace blocksim
