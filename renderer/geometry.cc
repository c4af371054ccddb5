#include "renderer/geometry.h"

#include <algorithm>
#include <optional>
#include <utility>

namespace blocksim::renderer {
namespace {

// The parameter interval [t0, t1] of a + t (b - a) inside `rect`, if any.
std::optional<std::pair<double, double>> ClipSegment(Point a, Point b, const Rect& rect) {
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {a.x - rect.left, rect.right - a.x, a.y - rect.top, rect.bottom - a.y};
  double t0 = 0;
  double t1 = 1;
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0) {
      if (q[i] < 0) return std::nullopt;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0) {
      t0 = std::max(t0, t);
    } else {
      t1 = std::min(t1, t);
    }
    if (t0 > t1) return std::nullopt;
  }
  return std::pair{t0, t1};
}

Point Lerp(Point a, Point b, double t) { return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)}; }

}  // namespace

double OverlapArea(const Rect& a, const Rect& b) {
  const double w = std::min(a.right, b.right) - std::max(a.left, b.left);
  const double h = std::min(a.bottom, b.bottom) - std::max(a.top, b.top);
  return w > 0 && h > 0 ? w * h : 0;
}

bool SegmentIntersectsRect(Point a, Point b, const Rect& rect) {
  return ClipSegment(a, b, rect).has_value();
}

std::vector<Polyline> ClipPolyline(std::span<const Point> points, const Rect& clip) {
  std::vector<Polyline> pieces;
  if (points.size() == 1) {
    if (clip.Contains(points[0])) pieces.push_back({points[0]});
    return pieces;
  }
  Polyline current;
  const auto finish = [&] {
    if (!current.empty()) pieces.push_back(std::move(current));
    current.clear();
  };
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const auto interval = ClipSegment(points[i], points[i + 1], clip);
    if (!interval) {
      finish();
      continue;
    }
    const auto [t0, t1] = *interval;
    // A segment entering from outside starts a new piece; one starting inside continues it.
    if (current.empty() || t0 > 0) {
      finish();
      current.push_back(t0 > 0 ? Lerp(points[i], points[i + 1], t0) : points[i]);
    }
    current.push_back(t1 < 1 ? Lerp(points[i], points[i + 1], t1) : points[i + 1]);
    if (t1 < 1) finish();
  }
  finish();
  return pieces;
}

}  // namespace blocksim::renderer
