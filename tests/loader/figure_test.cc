#include <gtest/gtest.h>

#include "tests/loader/loader_test_util.h"

namespace blocksim::loader_test {
namespace {

TEST(FigureTest, ReadsFiguresAxesLinesAndInsets) {
  const LoadedDiagram loaded =
      Load(test_support::SourceDir() + "/tests/loader/data/diagrams/cascade_step.xml").loaded;
  ASSERT_EQ(loaded.figures.size(), 1u);
  const FigureSpec& figure = loaded.figures[0];
  EXPECT_EQ(figure.file, "cascade_step.png");
  EXPECT_EQ(figure.width, 800);
  EXPECT_EQ(figure.height, 600);
  EXPECT_EQ(figure.rows, 2);
  EXPECT_EQ(figure.cols, 1);
  EXPECT_EQ(figure.title, "Two lags");
  ASSERT_EQ(figure.axes.size(), 2u);
  const FigureAxesSpec& top = figure.axes[0];
  EXPECT_EQ(top.title, "Outputs");
  EXPECT_EQ(top.xlabel, "t [s]");
  EXPECT_FALSE(top.xlim);
  ASSERT_TRUE(top.ylim);
  EXPECT_EQ(*top.ylim, std::make_pair(-0.1, 2.2));
  EXPECT_EQ(top.legend, "lower right");
  ASSERT_EQ(top.lines.size(), 2u);
  EXPECT_EQ(top.lines[0].signal, "y");
  EXPECT_EQ(top.lines[0].label, "cascade");
  EXPECT_EQ(top.lines[0].color, "tab:blue");
  EXPECT_EQ(top.lines[0].width, 2);
  EXPECT_EQ(top.lines[0].dash, "solid");  // the default
  EXPECT_EQ(top.lines[1].color, "#ff7f0e");
  EXPECT_EQ(top.lines[1].dash, "dashed");
  ASSERT_EQ(top.insets.size(), 1u);
  EXPECT_EQ(top.insets[0].xlim, std::make_pair(0.0, 0.2));
  EXPECT_EQ(top.insets[0].corner, "upper left");
  const FigureAxesSpec& bottom = figure.axes[1];
  EXPECT_EQ(bottom.row, 1);
  EXPECT_EQ(bottom.legend, "none");
  EXPECT_EQ(bottom.lines[0].label, "shaped");  // a line without a label is labelled by its signal
  EXPECT_EQ(bottom.lines[0].color, "");        // the palette's next color
}

class FigureErrorTest : public testing::Test {
 protected:
  // A diagram logging "w" whose figure is `figure`; the figure starts on line 5.
  testing::AssertionResult FailsAtLine(const std::string& figure, const std::string& line_column,
                                       const std::vector<std::string>& fragments) {
    const std::string path = files_.Write(
        "d.xml", "<diagram>\n  <log>\n    <signal port=\"m.y\" as=\"w\"/>\n  </log>\n" + figure +
                     "\n</diagram>");
    return test_support::FailsAt([&] { Load(path); }, path + ":" + line_column, fragments);
  }

  test_support::ScratchDir files_;
};

TEST_F(FigureErrorTest, PlainNumbersOnly) {
  EXPECT_TRUE(FailsAtLine("<figure file=\"f.png\" width=\"2*400\"><axes/></figure>", "5:1",
                          {"attribute 'width' of <figure> must be a whole number of at least 16, "
                           "got '2*400'"}));
  EXPECT_TRUE(FailsAtLine("<figure file=\"f.png\">\n  <axes ylim=\"1\"/></figure>", "6:3",
                          {"attribute 'ylim' of <axes> must be two numbers 'low high'"}));
  EXPECT_TRUE(FailsAtLine("<figure file=\"f.png\">\n  <axes xlim=\"2 1\"/></figure>", "6:3",
                          {"low < high, got '2 1'"}));
  EXPECT_TRUE(FailsAtLine(
      "<figure file=\"f.png\">\n  <axes>\n    <line signal=\"w\" width=\"thick\"/></axes></figure>",
      "7:5", {"attribute 'width' of <line> must be a number, got 'thick'"}));
}

TEST_F(FigureErrorTest, StylesFromTheDocumentedSets) {
  EXPECT_TRUE(FailsAtLine(
      "<figure file=\"f.png\">\n  <axes>\n    <line signal=\"w\" "
      "color=\"tab:teal\"/></axes></figure>",
      "7:5", {"attribute 'color' of <line> must be '#rrggbb' or one of 'tab:blue'", "tab:teal"}));
  EXPECT_TRUE(FailsAtLine(
      "<figure file=\"f.png\">\n  <axes>\n    <line signal=\"w\" dash=\"dots\"/></axes></figure>",
      "7:5", {"attribute 'dash' of <line> must be one of 'solid', 'dashed', 'dotted', 'dashdot'"}));
  EXPECT_TRUE(FailsAtLine("<figure file=\"f.png\">\n  <axes legend=\"top\"/></figure>", "6:3",
                          {"attribute 'legend' of <axes> must be 'none' or one of 'best'"}));
  EXPECT_TRUE(FailsAtLine(
      "<figure file=\"f.png\">\n  <axes>\n    <inset xlim=\"0 1\" ylim=\"0 1\" corner=\"middle\"/>"
      "</axes></figure>",
      "7:5", {"attribute 'corner' of <inset> must be one of 'best', 'upper right'"}));
}

TEST_F(FigureErrorTest, AxesInsideTheGridWithoutOverlap) {
  EXPECT_TRUE(FailsAtLine("<figure file=\"f.png\" rows=\"2\">\n  <axes row=\"2\"/></figure>", "6:3",
                          {"<axes> at row 2, col 0 does not fit the figure's 2x1 grid"}));
  EXPECT_TRUE(FailsAtLine(
      "<figure file=\"f.png\" rows=\"2\" cols=\"2\">\n  <axes row=\"0\" col=\"1\" row-span=\"3\"/>"
      "</figure>",
      "6:3", {"does not fit the figure's 2x2 grid"}));
  const std::string path = files_.Write(
      "d.xml",
      "<diagram>\n<figure file=\"f.png\" rows=\"2\" cols=\"2\">\n  <axes col-span=\"2\"/>\n"
      "  <axes row=\"0\" col=\"1\"/>\n</figure></diagram>");
  EXPECT_TRUE(test_support::FailsAt([&] { Load(path); }, path + ":4:3",
                                    {"<axes> overlaps the <axes> at " + path + ":3:3"}));
}

TEST_F(FigureErrorTest, FileAndAxesRequired) {
  EXPECT_TRUE(FailsAtLine("<figure><axes/></figure>", "5:1", {"<figure> needs attribute 'file'"}));
  EXPECT_TRUE(FailsAtLine("<figure file=\"f.svg\"><axes/></figure>", "5:1",
                          {"must name a .png file, got 'f.svg'"}));
  EXPECT_TRUE(
      FailsAtLine("<figure file=\"f.png\"/>", "5:1", {"<figure> needs at least one <axes>"}));
}

}  // namespace
}  // namespace blocksim::loader_test
