#pragma once
// Pixel-space geometry shared by layout and drawing. Coordinates are pixels with the origin at
// the top-left corner of the image and y growing downwards; pixel (i, j) covers
// [i, i + 1) x [j, j + 1), so its centre is (i + 0.5, j + 0.5).

#include <span>
#include <vector>

namespace blocksim::renderer {

struct Point {
  double x = 0;
  double y = 0;
};

struct Rect {
  double left = 0;
  double top = 0;
  double right = 0;
  double bottom = 0;

  double width() const { return right - left; }
  double height() const { return bottom - top; }
  bool Contains(Point p) const {
    return p.x >= left && p.x <= right && p.y >= top && p.y <= bottom;
  }
  Rect Inflated(double d) const { return {left - d, top - d, right + d, bottom + d}; }

  friend bool operator==(const Rect&, const Rect&) = default;
};

using Polyline = std::vector<Point>;

double OverlapArea(const Rect& a, const Rect& b);

// True when the segment a-b has a point inside `rect` (Liang-Barsky).
bool SegmentIntersectsRect(Point a, Point b, const Rect& rect);

// The parts of a polyline inside `clip`, as separate polylines. A one-point polyline is kept when
// the point is inside. Clipping before drawing keeps far-away samples from reaching the
// rasterizer as huge coordinates.
std::vector<Polyline> ClipPolyline(std::span<const Point> points, const Rect& clip);

}  // namespace blocksim::renderer
