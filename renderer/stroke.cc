#include "renderer/stroke.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace blocksim::renderer {
namespace {

struct Profile {
  double inner;     // radius out to which coverage is full
  double outer;     // radius at which coverage reaches zero
  double coverage;  // the full coverage
};

Profile ProfileFor(double width) {
  const double outer = width / 2 + 0.5;
  // A line thinner than a pixel: a tent whose area across the line, coverage * outer, is w.
  const double coverage = width >= 1 ? 1 : width / outer;
  return {std::max(0.0, width / 2 - 0.5), outer, coverage};
}

class TriangleSink {
 public:
  explicit TriangleSink(std::vector<CoverageVertex>* out) : out_(out) {}

  void Triangle(Point a, double ca, Point b, double cb, Point c, double cc) {
    out_->push_back(Vertex(a, ca));
    out_->push_back(Vertex(b, cb));
    out_->push_back(Vertex(c, cc));
  }
  // The quad a-b-c-d (in order around it), coverage ca at a and b, cd at c and d.
  void Quad(Point a, Point b, double cab, Point c, Point d, double ccd) {
    Triangle(a, cab, b, cab, c, ccd);
    Triangle(a, cab, c, ccd, d, ccd);
  }

 private:
  static CoverageVertex Vertex(Point p, double coverage) {
    return {static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(coverage)};
  }
  std::vector<CoverageVertex>* out_;
};

Point Offset(Point p, double dx, double dy, double r) { return {p.x + dx * r, p.y + dy * r}; }

void AppendBand(Point a, Point b, const Profile& profile, TriangleSink& sink) {
  const double length = std::hypot(b.x - a.x, b.y - a.y);
  if (length == 0) return;
  const double nx = -(b.y - a.y) / length;
  const double ny = (b.x - a.x) / length;
  const double c = profile.coverage;
  for (double side : {-1.0, 1.0}) {
    const Point a_in = Offset(a, nx, ny, side * profile.inner);
    const Point b_in = Offset(b, nx, ny, side * profile.inner);
    sink.Quad(a_in, b_in, c, Offset(b, nx, ny, side * profile.outer),
              Offset(a, nx, ny, side * profile.outer), 0);
  }
  if (profile.inner > 0) {
    sink.Quad(Offset(a, nx, ny, -profile.inner), Offset(b, nx, ny, -profile.inner), c,
              Offset(b, nx, ny, profile.inner), Offset(a, nx, ny, profile.inner), c);
  }
}

// A fan of the round profile about p from angle `from` through `sweep` radians.
void AppendArc(Point p, double from, double sweep, const Profile& profile, TriangleSink& sink) {
  // Chords about two pixels long keep the rim within a tenth of a pixel of the circle.
  const int full_circle =
      std::max(8, static_cast<int>(std::ceil(std::numbers::pi * profile.outer)));
  const int segments = std::max(
      1, static_cast<int>(std::ceil(std::abs(sweep) / (2 * std::numbers::pi) * full_circle)));
  const double c = profile.coverage;
  for (int i = 0; i < segments; ++i) {
    const double a0 = from + sweep * i / segments;
    const double a1 = from + sweep * (i + 1) / segments;
    const double c0 = std::cos(a0), s0 = std::sin(a0), c1 = std::cos(a1), s1 = std::sin(a1);
    const Point in0 = Offset(p, c0, s0, profile.inner);
    const Point in1 = Offset(p, c1, s1, profile.inner);
    sink.Quad(in0, in1, c, Offset(p, c1, s1, profile.outer), Offset(p, c0, s0, profile.outer), 0);
    if (profile.inner > 0) sink.Triangle(p, c, in0, c, in1, c);
  }
}

double Direction(Point a, Point b) { return std::atan2(b.y - a.y, b.x - a.x); }

// Consecutive equal points carry no direction: drop the repeats.
std::vector<Point> WithoutRepeats(std::span<const Point> polyline) {
  std::vector<Point> points;
  for (const Point& p : polyline) {
    if (points.empty() || p.x != points.back().x || p.y != points.back().y) points.push_back(p);
  }
  return points;
}

}  // namespace

void AppendStroke(std::span<const Point> polyline, double width,
                  std::vector<CoverageVertex>* triangles) {
  const Profile profile = ProfileFor(width);
  TriangleSink sink(triangles);
  const std::vector<Point> points = WithoutRepeats(polyline);
  if (points.empty()) return;
  constexpr double kPi = std::numbers::pi;
  if (points.size() == 1) {
    AppendArc(points[0], 0, 2 * kPi, profile, sink);
    return;
  }
  for (std::size_t i = 0; i + 1 < points.size(); ++i)
    AppendBand(points[i], points[i + 1], profile, sink);
  // Round caps: half discs behind the first point and beyond the last.
  const std::size_t last = points.size() - 1;
  AppendArc(points[0], Direction(points[0], points[1]) + kPi / 2, kPi, profile, sink);
  AppendArc(points[last], Direction(points[last - 1], points[last]) - kPi / 2, kPi, profile, sink);
  // Round joins: the bands overlap on the inside of a turn, so only the wedge on the outside,
  // between the two bands' edges, needs filling.
  for (std::size_t i = 1; i < last; ++i) {
    const double in = Direction(points[i - 1], points[i]);
    double turn = Direction(points[i], points[i + 1]) - in;
    turn = std::remainder(turn, 2 * kPi);  // in [-pi, pi]
    if (turn == 0) continue;
    // Turning towards +y (clockwise on screen) leaves the gap on the -normal side.
    const double edge = turn > 0 ? in - kPi / 2 : in + kPi / 2;
    AppendArc(points[i], edge, turn, profile, sink);
  }
}

std::vector<double> DashPattern(DashStyle style, double width) {
  std::vector<double> pattern;
  switch (style) {
    case DashStyle::kSolid:
      break;
    case DashStyle::kDashed:
      pattern = {3.7, 1.6};
      break;
    case DashStyle::kDotted:
      pattern = {1.0, 1.65};
      break;
    case DashStyle::kDashDot:
      pattern = {6.4, 1.6, 1.0, 1.6};
      break;
  }
  // Thin lines keep the pattern of a 1 px line so that their dashes stay visible.
  for (double& length : pattern) length *= std::max(width, 1.0);
  return pattern;
}

std::vector<Polyline> DashPolyline(std::span<const Point> polyline, std::span<const double> pattern,
                                   double width) {
  std::vector<Polyline> dashes;
  if (polyline.empty()) return dashes;
  std::vector<double> adjusted(pattern.begin(), pattern.end());
  for (std::size_t i = 0; i < adjusted.size(); ++i) {
    adjusted[i] = i % 2 == 0 ? std::max(0.0, adjusted[i] - width) : adjusted[i] + width;
  }
  std::size_t phase = 0;
  double left = adjusted[0];  // length still to go in the current phase
  Polyline current = {polyline[0]};
  for (std::size_t i = 0; i + 1 < polyline.size(); ++i) {
    const Point a = polyline[i];
    const Point b = polyline[i + 1];
    const double length = std::hypot(b.x - a.x, b.y - a.y);
    double done = 0;
    while (length - done > left) {
      done += left;
      const Point p = {a.x + (b.x - a.x) * done / length, a.y + (b.y - a.y) * done / length};
      if (phase % 2 == 0) {
        current.push_back(p);
        dashes.push_back(std::move(current));
        current.clear();
      } else {
        current = {p};
      }
      phase = (phase + 1) % adjusted.size();
      left = adjusted[phase];
    }
    left -= length - done;
    if (phase % 2 == 0) current.push_back(b);
  }
  if (phase % 2 == 0) dashes.push_back(std::move(current));
  return dashes;
}

}  // namespace blocksim::renderer
