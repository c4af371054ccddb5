#include "renderer/panel_layout.h"

#include <algorithm>
#include <cmath>

#include "renderer/decimate.h"

namespace blocksim::renderer {
namespace {

bool LabelsCollide(const AxisLayout& axis, bool horizontal, double font,
                   const TextMeasurer& measurer) {
  const double gap = 0.5 * font;
  for (std::size_t i = 0; i + 1 < axis.ticks.values.size(); ++i) {
    const double distance =
        std::abs(axis.ToPixel(axis.ticks.values[i + 1]) - axis.ToPixel(axis.ticks.values[i]));
    const TextExtent a = measurer.Measure(axis.ticks.labels[i], font);
    const TextExtent b = measurer.Measure(axis.ticks.labels[i + 1], font);
    const double needed = horizontal ? (a.width + b.width) / 2 + gap
                                     : (a.ascent + a.descent + b.ascent + b.descent) / 2 + gap / 2;
    if (distance < needed) return true;
  }
  return false;
}

// The axis with the most ticks (matplotlib's spacing: three characters per x label, two per y
// label) whose labels do not touch.
AxisLayout FitAxis(double lo, double hi, double pixel_lo, double pixel_hi, bool horizontal,
                   double font, const TextMeasurer& measurer) {
  AxisLayout axis{lo, hi, pixel_lo, pixel_hi, {}};
  int intervals = MaxTickIntervals(std::abs(pixel_hi - pixel_lo), (horizontal ? 3.0 : 2.0) * font);
  for (;; --intervals) {
    axis.ticks = ComputeTicks(lo, hi, intervals);
    if (intervals == 1 || !LabelsCollide(axis, horizontal, font, measurer)) return axis;
  }
}

double MaxLabelHeight(const TickSet& ticks, double font, const TextMeasurer& measurer) {
  double height = 0;
  for (const std::string& label : ticks.labels) {
    const TextExtent extent = measurer.Measure(label, font);
    height = std::max(height, extent.ascent + extent.descent);
  }
  return height;
}

// Splits the finite samples of a series into runs of pixel points; a non-finite sample (or one
// too far out to map) ends a run.
std::vector<Polyline> PixelRuns(const Series& series, const PanelLayout& panel) {
  std::vector<Polyline> runs(1);
  for (std::size_t i = 0; i < series.x.size(); ++i) {
    const Point p{panel.x.ToPixel(series.x[i]), panel.y.ToPixel(series.y[i])};
    if (std::isfinite(p.x) && std::isfinite(p.y)) {
      runs.back().push_back(p);
    } else if (!runs.back().empty()) {
      runs.emplace_back();
    }
  }
  if (runs.back().empty()) runs.pop_back();
  return runs;
}

}  // namespace

Rect SnapToPixelCentres(const Rect& rect) {
  const auto snap = [](double v) { return std::floor(v) + 0.5; };
  return {snap(rect.left), snap(rect.top), snap(rect.right), snap(rect.bottom)};
}

void LayoutTicks(double x_lo, double x_hi, double y_lo, double y_hi, double font,
                 const Theme& theme, const TextMeasurer& measurer, PanelLayout* panel) {
  const Rect& plot = panel->plot;
  panel->x = FitAxis(x_lo, x_hi, plot.left, plot.right, true, font, measurer);
  panel->y = FitAxis(y_lo, y_hi, plot.bottom, plot.top, false, font, measurer);
  const double x_labels_top = plot.bottom + panel->tick_length + theme.tick_pad;
  const double y_labels_right = plot.left - panel->tick_length - theme.tick_pad;
  for (std::size_t i = 0; i < panel->x.ticks.values.size(); ++i) {
    panel->texts.push_back({panel->x.ticks.labels[i],
                            font,
                            {panel->x.ToPixel(panel->x.ticks.values[i]), x_labels_top},
                            HAlign::kCenter,
                            VAlign::kTop});
  }
  for (std::size_t i = 0; i < panel->y.ticks.values.size(); ++i) {
    panel->texts.push_back({panel->y.ticks.labels[i],
                            font,
                            {y_labels_right, panel->y.ToPixel(panel->y.ticks.values[i])},
                            HAlign::kRight,
                            VAlign::kCenter});
  }
  if (!panel->x.ticks.multiplier.empty()) {
    const double top =
        x_labels_top + MaxLabelHeight(panel->x.ticks, font, measurer) + theme.tick_pad;
    panel->texts.push_back(
        {panel->x.ticks.multiplier, font, {plot.right, top}, HAlign::kRight, VAlign::kTop});
  }
  if (!panel->y.ticks.multiplier.empty()) {
    panel->texts.push_back({panel->y.ticks.multiplier,
                            font,
                            {plot.left, plot.top - theme.tick_pad},
                            HAlign::kLeft,
                            VAlign::kBottom});
  }
}

double TickLabelsBottom(const PanelLayout& panel, const TextMeasurer& measurer) {
  double bottom = panel.plot.bottom + panel.tick_length;
  for (const TextItem& item : panel.texts) {
    if (!item.vertical && item.anchor.y > panel.plot.bottom + 0.5) {
      bottom = std::max(bottom, item.Bounds(measurer).bottom);
    }
  }
  return bottom;
}

double TickLabelsLeft(const PanelLayout& panel, const TextMeasurer& measurer) {
  double left = panel.plot.left - panel.tick_length;
  for (const TextItem& item : panel.texts) {
    if (item.h == HAlign::kRight && item.anchor.x < panel.plot.left) {
      left = std::min(left, item.Bounds(measurer).left);
    }
  }
  return left;
}

Rect Extent(const PanelLayout& panel, const TextMeasurer& measurer) {
  Rect extent = panel.plot.Inflated(panel.tick_length);
  for (const TextItem& item : panel.texts) {
    const Rect bounds = item.Bounds(measurer);
    extent = {std::min(extent.left, bounds.left), std::min(extent.top, bounds.top),
              std::max(extent.right, bounds.right), std::max(extent.bottom, bounds.bottom)};
  }
  return extent;
}

Margins MarginsOf(const PanelLayout& panel, const TextMeasurer& measurer) {
  const Rect extent = Extent(panel, measurer);
  return {panel.plot.left - extent.left, panel.plot.top - extent.top,
          extent.right - panel.plot.right, extent.bottom - panel.plot.bottom};
}

void AddSeriesPaths(const std::vector<Series>& series, const std::vector<LineStyle>& styles,
                    PanelLayout* panel) {
  for (std::size_t s = 0; s < series.size(); ++s) {
    SeriesPath path{styles[s], {}};
    const Rect clip = panel->plot.Inflated(styles[s].width + 2);
    for (const Polyline& run : PixelRuns(series[s], *panel)) {
      const std::vector<Point> reduced = DecimateByColumn(run, panel->plot.left, panel->plot.right);
      for (Polyline& piece : ClipPolyline(reduced, clip)) path.lines.push_back(std::move(piece));
    }
    panel->series.push_back(std::move(path));
  }
}

double DataCovered(const Rect& rect, const PanelLayout& panel) {
  double covered = 0;
  for (const SeriesPath& path : panel.series) {
    for (const Polyline& line : path.lines) {
      for (std::size_t i = 0; i < line.size(); ++i) {
        if (rect.Contains(line[i])) ++covered;
        if (i + 1 < line.size() && SegmentIntersectsRect(line[i], line[i + 1], rect)) ++covered;
      }
    }
  }
  return covered;
}

}  // namespace blocksim::renderer
