#pragma once
// Reduction of long series to what a pixel grid can show.
//
// Consecutive points that fall in the same pixel column (floor(x)) are replaced by at most four
// of them, in their original order: the first, the lowest, the highest and the last. The drawn
// line then covers exactly the same vertical extent in every column (a single-sample peak is
// never lost) and enters and leaves each column where the full line does, so the picture does
// not change while a series of 1e6 samples shrinks to about 4 points per column. Points left of
// `left` or right of `right` are grouped into one column per side, since nothing there is seen
// but the segment that enters the plot.

#include <span>
#include <vector>

#include "renderer/geometry.h"

namespace blocksim::renderer {

std::vector<Point> DecimateByColumn(std::span<const Point> points, double left, double right);

}  // namespace blocksim::renderer
