#include "renderer/decimate.h"

#include <algorithm>
#include <cmath>

namespace blocksim::renderer {
namespace {

// The column of x, with everything outside [left, right] in one column on each side.
double ColumnOf(double x, double left, double right) {
  if (x < left) return std::floor(left) - 1;
  if (x > right) return std::floor(right) + 1;
  return std::floor(x);
}

// Appends the first, lowest, highest and last point of run [begin, end), in index order.
void AppendRun(std::span<const Point> points, std::size_t begin, std::size_t end,
               std::vector<Point>* out) {
  std::size_t lowest = begin;
  std::size_t highest = begin;
  for (std::size_t i = begin + 1; i < end; ++i) {
    if (points[i].y < points[lowest].y) lowest = i;
    if (points[i].y > points[highest].y) highest = i;
  }
  std::size_t kept[4] = {begin, std::min(lowest, highest), std::max(lowest, highest), end - 1};
  const std::size_t* last = std::unique(kept, kept + 4);
  for (const std::size_t* i = kept; i != last; ++i) out->push_back(points[*i]);
}

}  // namespace

std::vector<Point> DecimateByColumn(std::span<const Point> points, double left, double right) {
  std::vector<Point> out;
  std::size_t begin = 0;
  while (begin < points.size()) {
    const double column = ColumnOf(points[begin].x, left, right);
    std::size_t end = begin + 1;
    while (end < points.size() && ColumnOf(points[end].x, left, right) == column) ++end;
    AppendRun(points, begin, end, &out);
    begin = end;
  }
  return out;
}

}  // namespace blocksim::renderer
