#pragma once
// The pieces of a plot area's layout that main plots and insets share: ticks that fit, their
// labels, the series in pixels, and how much drawn data a rectangle would hide.

#include <vector>

#include "renderer/figure.h"
#include "renderer/layout.h"

namespace blocksim::renderer {

// A plot rectangle whose edges lie on pixel centres.
Rect SnapToPixelCentres(const Rect& rect);

// Sets panel->x and panel->y for the limits and the plot rectangle, with as many ticks as fit
// (labels of `font` px at least half a character apart), and appends the tick labels and any
// power-of-ten multiplier to panel->texts.
void LayoutTicks(double x_lo, double x_hi, double y_lo, double y_hi, double font,
                 const Theme& theme, const TextMeasurer& measurer, PanelLayout* panel);

// Where the tick labels end below the plot: the top edge for an x label under them.
double TickLabelsBottom(const PanelLayout& panel, const TextMeasurer& measurer);
// Where the y tick labels end left of the plot.
double TickLabelsLeft(const PanelLayout& panel, const TextMeasurer& measurer);

// The union of the texts' ink boxes and the plot rectangle.
Rect Extent(const PanelLayout& panel, const TextMeasurer& measurer);

// Space that a panel's texts take outside its plot rectangle, on each side.
struct Margins {
  double left = 0;
  double top = 0;
  double right = 0;
  double bottom = 0;
};
Margins MarginsOf(const PanelLayout& panel, const TextMeasurer& measurer);

// Appends the series, mapped to pixels, decimated per pixel column and clipped to a little more
// than the plot (the scissor box does the exact clipping).
void AddSeriesPaths(const std::vector<Series>& series, const std::vector<LineStyle>& styles,
                    PanelLayout* panel);

// How much of the drawn data `rect` would hide: vertices inside plus segments crossing it.
double DataCovered(const Rect& rect, const PanelLayout& panel);

}  // namespace blocksim::renderer
