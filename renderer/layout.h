#pragma once
// Layout: where everything of a figure goes, in pixels, computed without any drawing.
//
// The axes share one grid, as matplotlib's tight layout does: every column of plots has the
// same width and every gap is wide enough for the widest labels beside it, so neighbouring
// plots line up. Margins come from measured text (tick labels, axis labels, titles), and since
// the tick count depends on the plot size and the labels on the ticks, the layout is repeated
// until it no longer changes. Series are mapped to pixels, decimated per pixel column and
// clipped. The result is everything the painter needs: it computes nothing but draws.

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "renderer/color.h"
#include "renderer/figure.h"
#include "renderer/geometry.h"
#include "renderer/text.h"
#include "renderer/theme.h"
#include "renderer/ticks.h"

namespace blocksim::renderer {

// A linear map from data [lo, hi] to pixels [pixel_lo, pixel_hi] (for y, pixel_lo is the
// bottom edge, so pixel values fall as data values rise).
struct AxisLayout {
  double lo = 0;
  double hi = 1;
  double pixel_lo = 0;
  double pixel_hi = 1;
  TickSet ticks;

  double ToPixel(double value) const {
    const double pixel = pixel_lo + (value - lo) * (pixel_hi - pixel_lo) / (hi - lo);
    if (std::isfinite(pixel)) return pixel;
    // Limits such as -1e308 1e308 overflow the differences and the product; halved values and
    // the fraction of the span do not.
    return pixel_lo + (value / 2 - lo / 2) / (hi / 2 - lo / 2) * (pixel_hi - pixel_lo);
  }
};

struct TextItem {
  std::string text;
  double size = 0;
  Point anchor;
  HAlign h = HAlign::kLeft;
  VAlign v = VAlign::kBaseline;
  bool vertical = false;

  // The ink box (advance width along the baseline) in image pixels.
  Rect Bounds(const TextMeasurer& measurer) const;
};

struct LineStyle {
  Color color;
  double width = 1;
  DashStyle dash = DashStyle::kSolid;
};

// One series in pixels: its decimated, clipped polylines.
struct SeriesPath {
  LineStyle style;
  std::vector<Polyline> lines;
};

// A plot area with its axes, ticks, data and text: the main plot of an axes, or an inset.
// Plot edges lie on pixel centres so that the frame and the ticks are one pixel sharp.
struct PanelLayout {
  Rect plot;
  AxisLayout x;
  AxisLayout y;
  double tick_length = 0;
  bool grid = false;
  std::vector<SeriesPath> series;
  std::vector<TextItem> texts;  // tick labels, multipliers, title, axis labels
};

struct InsetLayout {
  PanelLayout panel;
  Rect backdrop;  // the white area under the inset and its tick labels
  Rect source;    // the zoomed rectangle in the main plot, in pixels
  std::vector<std::pair<Point, Point>> connectors;
};

struct LegendRow {
  LineStyle style;
  Point handle_start;
  Point handle_end;
  TextItem label;
};

struct LegendLayout {
  Rect box;
  std::vector<LegendRow> rows;
};

struct AxesLayout {
  PanelLayout main;
  std::vector<InsetLayout> insets;
  std::optional<LegendLayout> legend;
};

struct FigureLayout {
  int width = 0;
  int height = 0;
  Theme theme;
  std::vector<AxesLayout> axes;
  std::vector<TextItem> texts;  // the figure title
};

// Validates the figure (FigureError) and lays it out.
FigureLayout LayoutFigure(const Figure& figure, const TextMeasurer& measurer);

}  // namespace blocksim::renderer
