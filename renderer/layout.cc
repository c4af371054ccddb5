#include "renderer/layout.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "renderer/inset_layout.h"
#include "renderer/legend_layout.h"
#include "renderer/panel_layout.h"

namespace blocksim::renderer {
namespace {

struct Limits {
  double lo;
  double hi;
};

constexpr int kMaxLayoutPasses = 6;
constexpr double kLargest = std::numeric_limits<double>::max();

// The axis limits: fixed sides as given, free sides at the data extreme plus `margin` times the
// data span. A flat data range is widened first (by 5 % of its value, or by 1 around zero).
Limits ResolveLimits(const AxisRange& range, std::optional<Limits> data) {
  Limits limits = data.value_or(Limits{0, 1});
  if (limits.hi - limits.lo <= 1e-12 * std::max({1.0, std::abs(limits.lo), std::abs(limits.hi)})) {
    const double half = limits.lo == 0 ? 1 : 0.05 * std::abs(limits.lo);
    limits = {limits.lo - half, limits.hi + half};
  }
  const double span = std::min(limits.hi - limits.lo, kLargest);  // data from -1e308 to 1e308
  limits = {limits.lo - range.margin * span, limits.hi + range.margin * span};
  if (range.min) limits.lo = *range.min;
  if (range.max) limits.hi = *range.max;
  if (!(limits.lo < limits.hi)) {
    // One side is fixed beyond all the data: keep it and give the axis the data's span.
    limits = range.min ? Limits{limits.lo, limits.lo + span} : Limits{limits.hi - span, limits.hi};
  }
  // Near the largest doubles the widening, the margins or the span overflow, and a fixed side
  // far beyond the data may be too large for the span to move the other (1e300 + 0.1); the
  // axis keeps to finite, distinct limits.
  limits = {std::max(limits.lo, -kLargest), std::min(limits.hi, kLargest)};
  if (limits.lo == limits.hi) {
    if (limits.hi < kLargest) {
      limits.hi = std::nextafter(limits.hi, kLargest);
    } else {
      limits.lo = std::nextafter(limits.lo, -kLargest);
    }
  }
  return limits;
}

void Include(std::optional<Limits>& limits, double value) {
  if (!std::isfinite(value)) return;
  limits = limits ? Limits{std::min(limits->lo, value), std::max(limits->hi, value)}
                  : Limits{value, value};
}

// The y data range only counts samples inside the x limits, so that a fixed x window zooms.
std::pair<Limits, Limits> AxesLimits(const Axes& axes) {
  std::optional<Limits> x_data;
  for (const Series& series : axes.series) {
    for (std::size_t i = 0; i < series.x.size(); ++i) {
      if (std::isfinite(series.y[i])) Include(x_data, series.x[i]);
    }
  }
  const Limits x = ResolveLimits(axes.x_range, x_data);
  std::optional<Limits> y_data;
  for (const Series& series : axes.series) {
    for (std::size_t i = 0; i < series.x.size(); ++i) {
      if (series.x[i] >= x.lo && series.x[i] <= x.hi) Include(y_data, series.y[i]);
    }
  }
  return {x, ResolveLimits(axes.y_range, y_data)};
}

std::vector<LineStyle> SeriesStyles(const Axes& axes) {
  std::vector<LineStyle> styles;
  std::size_t next_palette_entry = 0;
  for (const Series& series : axes.series) {
    // As in matplotlib, a series with its own colour does not advance the colour cycle.
    const Color color = series.color.empty() ? Tab10()[next_palette_entry++ % Tab10().size()]
                                             : *ParseColor(series.color);
    styles.push_back({color, series.width, series.dash});
  }
  return styles;
}

// The main panel of an axes on `plot`: ticks, tick labels, title and axis labels.
PanelLayout MainPanel(const Axes& axes, Limits x, Limits y, const Rect& plot, const Theme& theme,
                      const TextMeasurer& measurer) {
  PanelLayout panel;
  panel.plot = plot;
  panel.tick_length = theme.tick_length;
  panel.grid = axes.grid;
  LayoutTicks(x.lo, x.hi, y.lo, y.hi, theme.tick_font, theme, measurer, &panel);
  const double center_x = (plot.left + plot.right) / 2;
  const double center_y = (plot.top + plot.bottom) / 2;
  if (!axes.x_label.empty()) {
    const double top = TickLabelsBottom(panel, measurer) + theme.label_pad;
    panel.texts.push_back({axes.x_label,
                           theme.label_font,
                           {center_x, top + measurer.Line(theme.label_font).ascender},
                           HAlign::kCenter,
                           VAlign::kBaseline});
  }
  if (!axes.y_label.empty()) {
    const double right = TickLabelsLeft(panel, measurer) - theme.label_pad;
    panel.texts.push_back({axes.y_label,
                           theme.label_font,
                           {right - measurer.Line(theme.label_font).descender, center_y},
                           HAlign::kCenter,
                           VAlign::kBaseline,
                           true});
  }
  if (!axes.title.empty()) {
    // Above the y multiplier, if there is one, so that the two never meet.
    double bottom = plot.top - theme.title_pad;
    for (const TextItem& item : panel.texts) {
      if (item.anchor.y < plot.top)
        bottom = std::min(bottom, item.Bounds(measurer).top - theme.tick_pad);
    }
    panel.texts.push_back({axes.title,
                           theme.title_font,
                           {center_x, bottom - measurer.Line(theme.title_font).descender},
                           HAlign::kCenter,
                           VAlign::kBaseline});
  }
  return panel;
}

// One axes along one direction of the grid: the cells it spans and the margins its labels need
// before its first cell and after its last.
struct Track {
  int first;
  int span;
  double before;
  double after;
};

std::vector<std::pair<double, double>> PlaceAlong(const std::vector<Track>& tracks, int cells,
                                                  double start, double end, double min_gap) {
  std::vector<double> before(cells + 1, 0), after(cells + 1, 0);
  for (const Track& t : tracks) {
    before[t.first] = std::max(before[t.first], t.before);
    after[t.first + t.span] = std::max(after[t.first + t.span], t.after);
  }
  double gap = min_gap;
  for (int i = 1; i < cells; ++i) gap = std::max(gap, after[i] + before[i] + min_gap);
  const double cell = (end - start - before[0] - after[cells] - (cells - 1) * gap) / cells;
  std::vector<std::pair<double, double>> placed;
  for (const Track& t : tracks) {
    const double lo = start + before[0] + t.first * (cell + gap);
    placed.emplace_back(lo, lo + t.span * cell + (t.span - 1) * gap);
  }
  return placed;
}

std::vector<Rect> GridPlots(const Figure& figure, const std::vector<Margins>& margins,
                            const Rect& area, double min_gap) {
  std::vector<Track> columns, rows;
  for (std::size_t a = 0; a < figure.axes.size(); ++a) {
    const Axes& axes = figure.axes[a];
    columns.push_back({axes.col, axes.col_span, margins[a].left, margins[a].right});
    rows.push_back({axes.row, axes.row_span, margins[a].top, margins[a].bottom});
  }
  const auto xs = PlaceAlong(columns, figure.cols, area.left, area.right, min_gap);
  const auto ys = PlaceAlong(rows, figure.rows, area.top, area.bottom, min_gap);
  std::vector<Rect> plots;
  for (std::size_t a = 0; a < figure.axes.size(); ++a) {
    const Rect plot{xs[a].first, ys[a].first, xs[a].second, ys[a].second};
    if (plot.width() < 8 || plot.height() < 8) {
      throw FigureError(figure.origin, "figure " + std::to_string(figure.width) + "x" +
                                           std::to_string(figure.height) +
                                           " px is too small for its axes and their labels");
    }
    plots.push_back(SnapToPixelCentres(plot));
  }
  return plots;
}

}  // namespace

Rect TextItem::Bounds(const TextMeasurer& measurer) const {
  const TextExtent extent = measurer.Measure(text, size);
  const Point pen = PenOrigin(extent, anchor, h, v, vertical);
  if (vertical) return {pen.x - extent.ascent, pen.y - extent.width, pen.x + extent.descent, pen.y};
  return {pen.x, pen.y - extent.ascent, pen.x + extent.width, pen.y + extent.descent};
}

FigureLayout LayoutFigure(const Figure& figure, const TextMeasurer& measurer) {
  ValidateFigure(figure);
  FigureLayout layout{figure.width, figure.height, ThemeFor(figure.font_size), {}, {}};
  const Theme& theme = layout.theme;

  Rect area{theme.outer_pad, theme.outer_pad, figure.width - theme.outer_pad,
            figure.height - theme.outer_pad};
  if (!figure.title.empty()) {
    const LineMetrics line = measurer.Line(theme.figure_title_font);
    layout.texts.push_back({figure.title,
                            theme.figure_title_font,
                            {figure.width / 2.0, area.top + line.ascender},
                            HAlign::kCenter,
                            VAlign::kBaseline});
    area.top += line.ascender + line.descender + theme.title_pad;
  }

  std::vector<std::pair<Limits, Limits>> limits;
  for (const Axes& axes : figure.axes) limits.push_back(AxesLimits(axes));

  // Margins depend on the ticks, which depend on the plot sizes, which depend on the margins:
  // repeat until the plots stop moving, never letting a margin shrink so that it settles.
  std::vector<Margins> margins(figure.axes.size());
  std::vector<Rect> plots = GridPlots(figure, margins, area, theme.panel_gap);
  std::vector<PanelLayout> panels;
  const auto lay_out_panels = [&] {
    panels.clear();
    for (std::size_t a = 0; a < figure.axes.size(); ++a) {
      panels.push_back(
          MainPanel(figure.axes[a], limits[a].first, limits[a].second, plots[a], theme, measurer));
    }
  };
  bool settled = false;
  for (int pass = 0; pass < kMaxLayoutPasses && !settled; ++pass) {
    lay_out_panels();
    for (std::size_t a = 0; a < figure.axes.size(); ++a) {
      const Margins needed = MarginsOf(panels[a], measurer);
      margins[a] = {std::max(margins[a].left, needed.left), std::max(margins[a].top, needed.top),
                    std::max(margins[a].right, needed.right),
                    std::max(margins[a].bottom, needed.bottom)};
    }
    std::vector<Rect> next = GridPlots(figure, margins, area, theme.panel_gap);
    settled = next == plots;
    plots = std::move(next);
  }
  if (!settled) lay_out_panels();

  for (std::size_t a = 0; a < figure.axes.size(); ++a) {
    const Axes& axes = figure.axes[a];
    const std::vector<LineStyle> styles = SeriesStyles(axes);
    AxesLayout axes_layout;
    axes_layout.main = std::move(panels[a]);
    AddSeriesPaths(axes.series, styles, &axes_layout.main);
    axes_layout.insets = LayoutInsets(axes, styles, axes_layout.main, theme, measurer);
    axes_layout.legend =
        LayoutLegend(axes, styles, axes_layout.main, axes_layout.insets, theme, measurer);
    layout.axes.push_back(std::move(axes_layout));
  }
  return layout;
}

}  // namespace blocksim::renderer
