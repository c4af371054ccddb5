#include "renderer/painter.h"

#include <cmath>

namespace blocksim::renderer {
namespace {

// One-pixel lines through the pixels that hold their end points: a coordinate on a pixel centre,
// as the plot edges are, covers exactly that pixel.
void VerticalLine(Canvas& canvas, double x, double top, double bottom, const Color& color) {
  const double left = std::floor(x);
  canvas.DrawRectangle({left, std::floor(top), left + 1, std::floor(bottom) + 1}, color);
}

void HorizontalLine(Canvas& canvas, double y, double left, double right, const Color& color) {
  const double top = std::floor(y);
  canvas.DrawRectangle({std::floor(left), top, std::floor(right) + 1, top + 1}, color);
}

// A one-pixel outline through the pixels under the edges of `rect`.
void Outline(Canvas& canvas, const Rect& rect, const Color& color) {
  HorizontalLine(canvas, rect.top, rect.left, rect.right, color);
  HorizontalLine(canvas, rect.bottom, rect.left, rect.right, color);
  VerticalLine(canvas, rect.left, rect.top, rect.bottom, color);
  VerticalLine(canvas, rect.right, rect.top, rect.bottom, color);
}

void PaintGrid(const PanelLayout& panel, const Theme& theme, Canvas& canvas) {
  const Rect& plot = panel.plot;
  for (double value : panel.x.ticks.values) {
    VerticalLine(canvas, panel.x.ToPixel(value), plot.top, plot.bottom, theme.grid);
  }
  for (double value : panel.y.ticks.values) {
    HorizontalLine(canvas, panel.y.ToPixel(value), plot.left, plot.right, theme.grid);
  }
}

void PaintFrameAndTicks(const PanelLayout& panel, const Theme& theme, Canvas& canvas) {
  const Rect& plot = panel.plot;
  Outline(canvas, plot, theme.spine);
  const double length = std::round(panel.tick_length);
  for (double value : panel.x.ticks.values) {
    VerticalLine(canvas, panel.x.ToPixel(value), plot.bottom + 1, plot.bottom + length,
                 theme.spine);
  }
  for (double value : panel.y.ticks.values) {
    HorizontalLine(canvas, panel.y.ToPixel(value), plot.left - length, plot.left - 1, theme.spine);
  }
}

void PaintPanel(const PanelLayout& panel, const Theme& theme, Canvas& canvas) {
  if (panel.grid) PaintGrid(panel, theme, canvas);
  canvas.SetClip(panel.plot);
  for (const SeriesPath& series : panel.series) canvas.DrawPath(series.lines, series.style);
  canvas.SetClip(std::nullopt);
  PaintFrameAndTicks(panel, theme, canvas);
  for (const TextItem& text : panel.texts) canvas.DrawText(text, theme.text);
}

void PaintZoomMarks(const InsetLayout& inset, const Theme& theme, Canvas& canvas) {
  if (inset.source.width() <= 0) return;
  Outline(canvas, inset.source, theme.zoom_outline);
  for (const auto& [from, to] : inset.connectors) {
    canvas.DrawPath({{from, to}}, {theme.zoom_outline, 1.0, DashStyle::kSolid});
  }
}

void PaintLegend(const LegendLayout& legend, const Theme& theme, Canvas& canvas) {
  const Rect box = {std::floor(legend.box.left), std::floor(legend.box.top),
                    std::floor(legend.box.right), std::floor(legend.box.bottom)};
  canvas.DrawRectangle(box, theme.legend_face);
  Outline(canvas, box, theme.legend_edge);
  for (const LegendRow& row : legend.rows) {
    canvas.DrawPath({{row.handle_start, row.handle_end}}, row.style);
    canvas.DrawText(row.label, theme.text);
  }
}

}  // namespace

void Paint(const FigureLayout& layout, Canvas& canvas) {
  const Theme& theme = layout.theme;
  for (const AxesLayout& axes : layout.axes) {
    PaintPanel(axes.main, theme, canvas);
    for (const InsetLayout& inset : axes.insets) {
      PaintZoomMarks(inset, theme, canvas);
      canvas.DrawRectangle(inset.backdrop, theme.background);
      PaintPanel(inset.panel, theme, canvas);
    }
    if (axes.legend) PaintLegend(*axes.legend, theme, canvas);
  }
  for (const TextItem& text : layout.texts) canvas.DrawText(text, theme.text);
}

}  // namespace blocksim::renderer
