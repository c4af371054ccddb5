#include "renderer/figure.h"

#include <gtest/gtest.h>

#include <cmath>

#include "renderer/render.h"

namespace blocksim::renderer {
namespace {

Figure OneAxes() {
  Figure figure{.width = 400, .height = 300};
  figure.axes.push_back({.title = "Speed"});
  figure.axes[0].series.push_back({.x = {0, 1, 2}, .y = {0, 1, 4}, .label = "NLESO"});
  return figure;
}

// The message of the FigureError that validating `figure` throws.
std::string ErrorOf(const Figure& figure) {
  try {
    ValidateFigure(figure);
  } catch (const FigureError& error) {
    return error.what();
  }
  return "no error";
}

void ExpectError(const Figure& figure, const std::vector<std::string>& parts) {
  const std::string message = ErrorOf(figure);
  for (const std::string& part : parts) {
    EXPECT_NE(message.find(part), std::string::npos) << "'" << part << "' not in: " << message;
  }
}

TEST(FigureTest, ValidFigurePasses) { EXPECT_NO_THROW(ValidateFigure(OneAxes())); }

TEST(FigureTest, EmptyFigure) {
  ExpectError(Figure{}, {"figure has no axes"});
  EXPECT_THROW(RenderImage(Figure{}), FigureError);
}

TEST(FigureTest, AxesOutsideTheGrid) {
  Figure figure = OneAxes();
  figure.rows = 2;
  figure.axes[0].row = 1;
  figure.axes[0].row_span = 2;
  ExpectError(figure, {"axes 0 (\"Speed\")", "row 1, column 0", "outside the 2x1 grid"});
  figure.axes[0].row_span = 1;
  figure.axes[0].col = -1;
  ExpectError(figure, {"outside the 2x1 grid"});
}

TEST(FigureTest, OverlappingAxes) {
  Figure figure = OneAxes();
  figure.cols = 2;
  figure.axes[0].col_span = 2;
  figure.axes.push_back({.col = 1});
  ExpectError(figure, {"axes 1", "overlaps axes 0"});
}

TEST(FigureTest, UnknownColourNamesSeries) {
  Figure figure = OneAxes();
  figure.axes[0].series[0].color = "tab:teal";
  ExpectError(figure, {"axes 0 (\"Speed\"), series 0 (\"NLESO\")", "unknown colour \"tab:teal\""});
}

TEST(FigureTest, SizeMismatch) {
  Figure figure = OneAxes();
  figure.axes[0].series[0].y.pop_back();
  ExpectError(figure, {"series 0 (\"NLESO\")", "x has 3 values but y has 2"});
}

TEST(FigureTest, OriginIsReported) {
  Figure figure = OneAxes();
  figure.axes[0].series[0].y.pop_back();
  figure.axes[0].series[0].origin = {"fig.xml:12:7"};
  EXPECT_EQ(ErrorOf(figure).rfind("fig.xml:12:7: error:", 0), 0u) << ErrorOf(figure);
}

TEST(FigureTest, BadLimitsWidthsAndInsets) {
  Figure figure = OneAxes();
  figure.axes[0].y_range = {.min = 1, .max = 1};
  ExpectError(figure, {"y limits [1, 1] are not increasing"});
  figure = OneAxes();
  figure.axes[0].x_range.max = INFINITY;
  ExpectError(figure, {"x limit inf is not a finite number"});
  figure = OneAxes();
  figure.axes[0].series[0].width = 0;
  ExpectError(figure, {"line width 0 must be a positive number"});
  figure = OneAxes();
  figure.axes[0].insets.push_back({.x0 = 2, .x1 = 1});
  ExpectError(figure, {"inset 0", "is empty"});
}

// Limits the fuzzer's layouts ran into: a 2e9-row grid allocated gigabytes per layout pass, a
// line 1e6 px wide hundreds of megabytes of round joins, and row + row-span overflowed int.
TEST(FigureTest, GridsLineWidthsAndSpansHaveLimits) {
  Figure figure = OneAxes();
  figure.rows = 2000000000;
  ExpectError(figure, {"figure grid 2000000000x1", "at most 64 rows and columns"});
  figure = OneAxes();
  figure.axes[0].series[0].width = 1e6;
  ExpectError(figure, {"line width 1e+06 must be a positive number of pixels, at most 100"});
  figure = OneAxes();
  figure.axes[0].row = 2147483647;
  figure.axes[0].row_span = 2147483647;
  ExpectError(figure, {"lies outside the 1x1 grid"});
  figure = OneAxes();
  figure.rows = 64;
  figure.axes[0].series[0].width = 100;
  EXPECT_EQ(ErrorOf(figure), "no error");
}

TEST(FigureTest, BadFigureSize) {
  Figure figure = OneAxes();
  figure.width = 0;
  ExpectError(figure, {"figure size 0x300 px is outside"});
}

TEST(FigureTest, TooSmallForItsLabels) {
  Figure figure = OneAxes();
  figure.width = 40;
  figure.height = 40;
  figure.axes[0].y_label = "a long label for a small figure";
  EXPECT_THROW(RenderImage(figure), FigureError);
}

TEST(FigureTest, ParsesNames) {
  EXPECT_EQ(ParseDashStyle("--"), DashStyle::kDashed);
  EXPECT_EQ(ParseDashStyle("dashdot"), DashStyle::kDashDot);
  EXPECT_FALSE(ParseDashStyle("wavy"));
  EXPECT_EQ(ParseLegendLocation("none"), LegendLocation::kNone);
  EXPECT_EQ(ParseLegendLocation("lower left"), LegendLocation::kLowerLeft);
  EXPECT_EQ(ParseInsetLocation("best"), InsetLocation::kBest);
  EXPECT_FALSE(ParseInsetLocation("none"));
}

}  // namespace
}  // namespace blocksim::renderer
