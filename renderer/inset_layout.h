#pragma once
// Inset close-ups. Each inset is a small panel with its own ticks (in a smaller font) on a white
// backdrop in a corner of the plot. "Best" takes the first corner, in the order upper right,
// upper left, lower left, lower right, that hides the least data without covering the zoomed
// rectangle or an earlier inset; when every corner would cover them, the inset is made smaller
// (down to half its size) until one does not. Up to two connector lines join corners of the
// zoomed rectangle to the same corners of the inset: those that cross neither box nor the
// inset's tick labels.

#include <vector>

#include "renderer/figure.h"
#include "renderer/layout.h"

namespace blocksim::renderer {

std::vector<InsetLayout> LayoutInsets(const Axes& axes, const std::vector<LineStyle>& styles,
                                      const PanelLayout& main, const Theme& theme,
                                      const TextMeasurer& measurer);

}  // namespace blocksim::renderer
