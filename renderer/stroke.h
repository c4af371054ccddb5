#pragma once
// Anti-aliased strokes as triangles with a coverage value per vertex.
//
// A line of width w is the set of points within w/2 of the polyline: a band along each segment,
// a half disc beyond each end (round caps) and, at each join, the wedge of a disc that fills the
// gap the two bands leave on the outside of the turn (round joins). Its edge is blurred over one
// pixel, the width of a box filter: coverage is c out to r_in = max(0, w/2 - 1/2) from the centre
// line and falls linearly to 0 at r_out = w/2 + 1/2, with c = 1 for w >= 1 and c = w / r_out for
// thinner lines, so that the coverage integrated across the line is w at every width. The pieces
// overlap; the GL canvas combines them with a per-pixel maximum, so a pixel covered twice is not
// drawn darker and they join without seams. The result is the line's coverage to within the
// linear edge ramp, at any width and angle, with no multisample buffers.

#include <span>
#include <vector>

#include "renderer/figure.h"
#include "renderer/geometry.h"

namespace blocksim::renderer {

struct CoverageVertex {
  float x = 0;
  float y = 0;
  float coverage = 0;
};

// Appends the stroke of `polyline` as a triangle list (three vertices per triangle).
void AppendStroke(std::span<const Point> polyline, double width,
                  std::vector<CoverageVertex>* triangles);

// The on/off lengths of a dash style for a line of `width` pixels (empty for solid), scaled with
// the width as matplotlib does.
std::vector<double> DashPattern(DashStyle style, double width);

// Cuts a polyline into its dashes. Since every dash gets round caps of radius w/2, each dash is
// shortened by w and each gap lengthened by w so that the drawn pattern has the stated lengths;
// a dash shorter than w becomes a single point, drawn as a dot.
std::vector<Polyline> DashPolyline(std::span<const Point> polyline, std::span<const double> pattern,
                                   double width);

}  // namespace blocksim::renderer
