#include "renderer/layout.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "renderer/font.h"
#include "renderer/panel_layout.h"
#include "renderer/render.h"

namespace blocksim::renderer {
namespace {

std::vector<double> Range(double lo, double hi, int n) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back(lo + (hi - lo) * i / (n - 1));
  return v;
}

class LayoutTest : public ::testing::Test {
 protected:
  Font font_{DefaultFontPath()};
};

// A 2x2 figure with every kind of text: titles, labels, multipliers, legends, an inset.
Figure Busy() {
  Figure figure{.width = 1200, .height = 900, .rows = 2, .cols = 2, .title = "Figure title"};
  const std::vector<double> t = Range(0, 10, 5001);
  std::vector<double> peak, tiny, big;
  for (double ti : t) {
    peak.push_back(-139.6 * std::exp(-std::pow((ti - 5) / 0.05, 2)));
    tiny.push_back(1e-6 * (2 + std::sin(ti)));
    big.push_back(1e6 * ti);
  }
  for (int a = 0; a < 4; ++a) {
    Axes& axes = figure.axes.emplace_back();
    axes.row = a / 2;
    axes.col = a % 2;
    axes.title = "Axes title " + std::to_string(a);
    axes.x_label = "time (s)";
    axes.y_label = "a rather long y label";
  }
  figure.axes[0].series.push_back({.x = t, .y = peak, .label = "peak"});
  figure.axes[0].insets.push_back({.x0 = 4.8, .x1 = 5.2, .y0 = -150, .y1 = 10});
  figure.axes[1].series.push_back({.x = t, .y = tiny, .label = "tiny"});
  figure.axes[2].series.push_back({.x = big, .y = t, .label = "big x"});
  figure.axes[3].series.push_back({.x = t, .y = t, .label = "one"});
  figure.axes[3].series.push_back({.x = t, .y = peak, .label = "two"});
  return figure;
}

std::vector<TextItem> AllTexts(const FigureLayout& layout) {
  std::vector<TextItem> texts = layout.texts;
  for (const AxesLayout& axes : layout.axes) {
    texts.insert(texts.end(), axes.main.texts.begin(), axes.main.texts.end());
    for (const InsetLayout& inset : axes.insets) {
      texts.insert(texts.end(), inset.panel.texts.begin(), inset.panel.texts.end());
    }
    if (axes.legend) {
      for (const LegendRow& row : axes.legend->rows) texts.push_back(row.label);
    }
  }
  return texts;
}

TEST_F(LayoutTest, NoTextOverlapsAndAllTextIsInside) {
  const FigureLayout layout = LayoutFigure(Busy(), font_);
  const std::vector<TextItem> texts = AllTexts(layout);
  ASSERT_GT(texts.size(), 60u);
  for (std::size_t i = 0; i < texts.size(); ++i) {
    const Rect a = texts[i].Bounds(font_);
    EXPECT_GE(a.left, 0) << texts[i].text;
    EXPECT_GE(a.top, 0) << texts[i].text;
    EXPECT_LE(a.right, layout.width) << texts[i].text;
    EXPECT_LE(a.bottom, layout.height) << texts[i].text;
    for (std::size_t j = i + 1; j < texts.size(); ++j) {
      EXPECT_EQ(OverlapArea(a, texts[j].Bounds(font_)), 0)
          << "'" << texts[i].text << "' overlaps '" << texts[j].text << "'";
    }
  }
}

TEST_F(LayoutTest, MultipliersAppearForTinyAndHugeValues) {
  const FigureLayout layout = LayoutFigure(Busy(), font_);
  EXPECT_EQ(layout.axes[1].main.y.ticks.multiplier, "×10⁻⁶");
  EXPECT_EQ(layout.axes[2].main.x.ticks.multiplier, "×10⁷");
}

TEST_F(LayoutTest, GridColumnsAndRowsLineUp) {
  const FigureLayout layout = LayoutFigure(Busy(), font_);
  const auto& p = layout.axes;
  EXPECT_EQ(p[0].main.plot.left, p[2].main.plot.left);
  EXPECT_EQ(p[0].main.plot.right, p[2].main.plot.right);
  EXPECT_EQ(p[0].main.plot.top, p[1].main.plot.top);
  EXPECT_EQ(p[2].main.plot.bottom, p[3].main.plot.bottom);
  EXPECT_NEAR(p[0].main.plot.width(), p[1].main.plot.width(), 1);
  // Plot edges on pixel centres, for one-pixel sharp frames.
  EXPECT_EQ(p[0].main.plot.left - std::floor(p[0].main.plot.left), 0.5);
}

TEST_F(LayoutTest, AutoLimitsAddTheMargin) {
  Figure figure{.width = 600, .height = 400};
  figure.axes.push_back({});
  figure.axes[0].series.push_back({.x = {0, 10}, .y = {-1, 3}});
  const FigureLayout layout = LayoutFigure(figure, font_);
  // 5 % of the spans 10 and 4 on each side.
  EXPECT_DOUBLE_EQ(layout.axes[0].main.x.lo, -0.5);
  EXPECT_DOUBLE_EQ(layout.axes[0].main.x.hi, 10.5);
  EXPECT_DOUBLE_EQ(layout.axes[0].main.y.lo, -1.2);
  EXPECT_DOUBLE_EQ(layout.axes[0].main.y.hi, 3.2);
}

TEST_F(LayoutTest, FixedXLimitsZoomTheAutoY) {
  Figure figure{.width = 600, .height = 400};
  figure.axes.push_back({.x_range = {.min = 0, .max = 1}, .y_range = {.margin = 0}});
  figure.axes[0].series.push_back({.x = {0, 1, 2}, .y = {5, 6, 100}});
  const FigureLayout layout = LayoutFigure(figure, font_);
  EXPECT_EQ(layout.axes[0].main.x.lo, 0);
  EXPECT_EQ(layout.axes[0].main.x.hi, 1);
  EXPECT_EQ(layout.axes[0].main.y.lo, 5);  // the sample at x = 2 is out of view
  EXPECT_EQ(layout.axes[0].main.y.hi, 6);
}

TEST_F(LayoutTest, FlatDataGetsARange) {
  Figure figure{.width = 600, .height = 400};
  figure.axes.push_back({.y_range = {.margin = 0}});
  figure.axes[0].series.push_back({.x = {0, 1}, .y = {0, 0}});
  const FigureLayout layout = LayoutFigure(figure, font_);
  EXPECT_EQ(layout.axes[0].main.y.lo, -1);
  EXPECT_EQ(layout.axes[0].main.y.hi, 1);
}

// Data near the largest doubles made the margins overflow to infinite limits, and ComputeTicks
// then threw std::invalid_argument; a fixed side far beyond the data (1e300 above data near 1)
// left no span at all.
TEST_F(LayoutTest, LimitsStayFiniteAndDistinct) {
  for (const auto& [data, range] :
       {std::pair{std::vector<double>{-1e308, 1e308}, AxisRange{}},
        std::pair{std::vector<double>{1.7976931348623157e308, 1.7976931348623157e308}, AxisRange{}},
        std::pair{std::vector<double>{0, 1}, AxisRange{.min = 1e300}},
        std::pair{std::vector<double>{0, 1}, AxisRange{.max = -1.7976931348623157e308}}}) {
    Figure figure{.width = 600, .height = 400};
    figure.axes.push_back({.y_range = range});
    figure.axes[0].series.push_back({.x = {0, 1}, .y = data});
    const FigureLayout layout = LayoutFigure(figure, font_);
    const AxisLayout& y = layout.axes[0].main.y;
    SCOPED_TRACE(testing::Message() << data[0] << " " << data[1]);
    EXPECT_TRUE(std::isfinite(y.lo) && std::isfinite(y.hi) && y.lo < y.hi) << y.lo << " " << y.hi;
    for (double tick : y.ticks.values) {
      EXPECT_GE(y.ToPixel(tick), layout.axes[0].main.plot.top - 1e-6);
      EXPECT_LE(y.ToPixel(tick), layout.axes[0].main.plot.bottom + 1e-6);
    }
  }
}

TEST_F(LayoutTest, BestLegendAvoidsTheData) {
  // The diagonal y = x crosses the upper right and lower left corners; the upper left is free.
  Figure figure{.width = 600, .height = 400};
  figure.axes.push_back({});
  figure.axes[0].series.push_back({.x = Range(0, 1, 500), .y = Range(0, 1, 500), .label = "y = x"});
  const FigureLayout layout = LayoutFigure(figure, font_);
  ASSERT_TRUE(layout.axes[0].legend);
  const Rect box = layout.axes[0].legend->box;
  EXPECT_EQ(DataCovered(box, layout.axes[0].main), 0);
  EXPECT_LT(box.right, (layout.axes[0].main.plot.left + layout.axes[0].main.plot.right) / 2);
  EXPECT_LT(box.bottom, (layout.axes[0].main.plot.top + layout.axes[0].main.plot.bottom) / 2);
}

TEST_F(LayoutTest, NamedLegendCornerAndNone) {
  Figure figure{.width = 600, .height = 400};
  figure.axes.push_back({.legend = LegendLocation::kLowerRight});
  figure.axes[0].series.push_back({.x = {0, 1}, .y = {0, 1}, .label = "a"});
  const FigureLayout layout = LayoutFigure(figure, font_);
  const Rect plot = layout.axes[0].main.plot;
  const Rect box = layout.axes[0].legend->box;
  EXPECT_NEAR(plot.right - box.right, layout.theme.legend_inset, 1e-9);
  EXPECT_NEAR(plot.bottom - box.bottom, layout.theme.legend_inset, 1e-9);
  figure.axes[0].legend = LegendLocation::kNone;
  EXPECT_FALSE(LayoutFigure(figure, font_).axes[0].legend);
  figure.axes[0].legend = LegendLocation::kBest;
  figure.axes[0].series[0].label.clear();  // no labelled series, no legend
  EXPECT_FALSE(LayoutFigure(figure, font_).axes[0].legend);
}

TEST_F(LayoutTest, LegendStaysOffTheInset) {
  const FigureLayout layout = LayoutFigure(Busy(), font_);
  const AxesLayout& axes = layout.axes[0];
  ASSERT_EQ(axes.insets.size(), 1u);
  ASSERT_TRUE(axes.legend);
  EXPECT_EQ(OverlapArea(axes.legend->box, axes.insets[0].backdrop), 0);
  // Nor the rectangle it zooms, nor the lines between the two.
  EXPECT_EQ(OverlapArea(axes.legend->box, axes.insets[0].source), 0);
  for (const auto& [from, to] : axes.insets[0].connectors) {
    EXPECT_FALSE(SegmentIntersectsRect(from, to, axes.legend->box));
  }
  // Nor does the inset cover what it zooms.
  EXPECT_EQ(OverlapArea(axes.insets[0].backdrop, axes.insets[0].source), 0);
}

TEST_F(LayoutTest, PaletteCyclesOverSeriesWithoutColour) {
  Figure figure{.width = 600, .height = 400};
  figure.axes.push_back({});
  for (const char* color : {"", "black", "", ""}) {
    figure.axes[0].series.push_back({.x = {0, 1}, .y = {0, 1}, .color = color});
  }
  const FigureLayout layout = LayoutFigure(figure, font_);
  const auto& series = layout.axes[0].main.series;
  EXPECT_EQ(series[0].style.color, Tab10()[0]);
  EXPECT_EQ(series[1].style.color, (Color{0, 0, 0}));
  EXPECT_EQ(series[2].style.color, Tab10()[1]);  // black did not use up tab:orange
  EXPECT_EQ(series[3].style.color, Tab10()[2]);
}

TEST_F(LayoutTest, LongSeriesAreDecimated) {
  Figure figure{.width = 800, .height = 400};
  figure.axes.push_back({});
  std::vector<double> y;
  for (int i = 0; i < 100000; ++i) y.push_back(std::sin(i * 0.01) + (i == 54321 ? -50 : 0));
  figure.axes[0].series.push_back({.x = Range(0, 1, 100000), .y = y});
  const FigureLayout layout = LayoutFigure(figure, font_);
  const PanelLayout& panel = layout.axes[0].main;
  std::size_t points = 0;
  double lowest = -INFINITY;  // pixel y grows downwards: the lowest value has the largest y
  for (const Polyline& line : panel.series[0].lines) {
    points += line.size();
    for (Point p : line) lowest = std::max(lowest, p.y);
  }
  EXPECT_LE(points, 4 * static_cast<std::size_t>(panel.plot.width() + 2));
  EXPECT_NEAR(lowest, panel.y.ToPixel(*std::min_element(y.begin(), y.end())), 1e-9);
}

TEST_F(LayoutTest, GapsAtNonFiniteValues) {
  Figure figure{.width = 600, .height = 400};
  figure.axes.push_back({});
  figure.axes[0].series.push_back({.x = {0, 1, 2, 3, 4}, .y = {0, 1, NAN, 1, 0}});
  const FigureLayout layout = LayoutFigure(figure, font_);
  EXPECT_EQ(layout.axes[0].main.series[0].lines.size(), 2u);
}

}  // namespace
}  // namespace blocksim::renderer
