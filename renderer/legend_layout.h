#pragma once
// Legend size and placement. "Best" tries matplotlib's positions in matplotlib's order and
// keeps the first that hides the least drawn data (vertices inside plus segments crossing the
// box); a box over an inset, the rectangle it zooms or a line joining the two costs more than
// any amount of data. When every one of them hides
// some, it goes on to a grid of positions between them, so that a legend covers data only where
// no place in the plot is free.

#include <optional>
#include <vector>

#include "renderer/figure.h"
#include "renderer/layout.h"

namespace blocksim::renderer {

// Nothing when the legend is off or no series has a label.
std::optional<LegendLayout> LayoutLegend(const Axes& axes, const std::vector<LineStyle>& styles,
                                         const PanelLayout& main,
                                         const std::vector<InsetLayout>& insets, const Theme& theme,
                                         const TextMeasurer& measurer);

}  // namespace blocksim::renderer
