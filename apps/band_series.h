#pragma once
// A filled band between two curves, drawn with the renderer's only primitive, the line: one
// series that runs up and down between the curves in vertical strokes spaced closer than a
// pixel, so that the strokes merge into an area. A series' coverage is blended once per pixel,
// however often its strokes overlap (docs/renderer.md, Anti-aliasing), so a translucent colour
// fills the band evenly. The renderer's decimation keeps each pixel column's lowest and highest
// point, so the band's edges are as exact as a line's.

#include <string>
#include <vector>

#include "renderer/figure.h"

namespace blocksim {

// Strokes over the span of x, more than any plot is pixels wide.
inline constexpr int kBandStrokes = 4096;

// The band low(x) .. high(x), both linear between the given points (x ascending; a repeated x
// makes a vertical step, as a histogram's). Every given point has its stroke, and each interval
// gets as many more as it needs to keep them at most span / kBandStrokes apart.
renderer::Series BandSeries(const std::vector<double>& x, const std::vector<double>& low,
                            const std::vector<double>& high, std::string color, std::string label);

}  // namespace blocksim
