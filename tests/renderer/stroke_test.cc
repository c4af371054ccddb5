#include "renderer/stroke.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace blocksim::renderer {
namespace {

// The coverage GL would give point p: the largest of the triangles' interpolated values, as
// the MAX blend combines them.
double CoverageAt(const std::vector<CoverageVertex>& triangles, Point p) {
  double best = 0;
  for (std::size_t i = 0; i + 2 < triangles.size(); i += 3) {
    const CoverageVertex& a = triangles[i];
    const CoverageVertex& b = triangles[i + 1];
    const CoverageVertex& c = triangles[i + 2];
    const double det = (b.y - c.y) * (a.x - c.x) + (c.x - b.x) * (a.y - c.y);
    if (det == 0) continue;
    const double l1 = ((b.y - c.y) * (p.x - c.x) + (c.x - b.x) * (p.y - c.y)) / det;
    const double l2 = ((c.y - a.y) * (p.x - c.x) + (a.x - c.x) * (p.y - c.y)) / det;
    const double l3 = 1 - l1 - l2;
    if (l1 < -1e-9 || l2 < -1e-9 || l3 < -1e-9) continue;
    best = std::max(best, l1 * a.coverage + l2 * b.coverage + l3 * c.coverage);
  }
  return best;
}

// Coverage integrated along a line across the stroke: a box-filtered line of width w gives w.
double IntegralAcross(const std::vector<CoverageVertex>& triangles, Point from, Point to) {
  const int steps = 4000;
  double sum = 0;
  const double length = std::hypot(to.x - from.x, to.y - from.y);
  for (int i = 0; i < steps; ++i) {
    const double t = (i + 0.5) / steps;
    sum += CoverageAt(triangles, {from.x + t * (to.x - from.x), from.y + t * (to.y - from.y)});
  }
  return sum * length / steps;
}

class StrokeWidthTest : public ::testing::TestWithParam<double> {};

TEST_P(StrokeWidthTest, CoverageAcrossTheLineEqualsItsWidth) {
  const double width = GetParam();
  std::vector<CoverageVertex> triangles;
  AppendStroke(Polyline{{0, 0}, {20, 10}, {40, 0}}, width, &triangles);
  // Across the first segment at its middle (10, 5), along its normal.
  const double n = 1 / std::sqrt(5.0);
  const Point middle{10, 5};
  const double reach = width + 2;
  const double integral =
      IntegralAcross(triangles, {middle.x - reach * n, middle.y + reach * 2 * n},
                     {middle.x + reach * n, middle.y - reach * 2 * n});
  EXPECT_NEAR(integral, width, 0.01);
  // A dot is a disc alone; its cross-section through the centre has the same profile.
  std::vector<CoverageVertex> dot;
  AppendStroke(Polyline{{50, 50}}, width, &dot);
  // The disc is a polygon whose rim stays within a tenth of a pixel of the circle.
  EXPECT_NEAR(IntegralAcross(dot, {50 - reach, 50}, {50 + reach, 50}), width, 0.1);
}

INSTANTIATE_TEST_SUITE_P(Widths, StrokeWidthTest, ::testing::Values(0.5, 1.0, 2.0, 5.0, 12.0));

TEST(StrokeTest, RoundJoinFillsTheOuterCorner) {
  // Right, then down: the bands alone leave the corner beyond (10, 0) empty. (11, -1) is 1.41
  // from the vertex, inside r_in = 1.5 of a 4 px line, so the join must cover it fully.
  std::vector<CoverageVertex> triangles;
  AppendStroke(Polyline{{0, 0}, {10, 0}, {10, 10}}, 4, &triangles);
  EXPECT_NEAR(CoverageAt(triangles, {11, -1}), 1, 1e-6);
  // On the inside of the turn the bands already overlap; (9, 1) is covered by both.
  EXPECT_NEAR(CoverageAt(triangles, {9, 1}), 1, 1e-6);
  // Beyond r_out = 2.5 nothing is drawn.
  EXPECT_EQ(CoverageAt(triangles, {12, -2}), 0);
}

TEST(StrokeTest, NothingBeyondHalfWidthPlusHalfPixel) {
  std::vector<CoverageVertex> triangles;
  AppendStroke(Polyline{{0, 0}, {10, 0}}, 3, &triangles);
  for (const CoverageVertex& v : triangles) {
    // Distance from the segment (0, 0)-(10, 0).
    const double distance = std::hypot(v.x - std::clamp(v.x, 0.0f, 10.0f), v.y);
    EXPECT_LE(distance, 2.0 + 1e-5);
    EXPECT_GE(v.coverage, 0);
    EXPECT_LE(v.coverage, 1);
  }
}

double Length(const Polyline& line) {
  double length = 0;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    length += std::hypot(line[i + 1].x - line[i].x, line[i + 1].y - line[i].y);
  }
  return length;
}

TEST(StrokeTest, DashesHaveThePatternLengthsOnceCapped) {
  // Dashed at width 2: 7.4 on, 3.2 off. With round caps (w/2 each end) the polyline of a dash is
  // 7.4 - 2 long and the gap between polylines 3.2 + 2.
  const double width = 2;
  const std::vector<double> pattern = DashPattern(DashStyle::kDashed, width);
  ASSERT_EQ(pattern.size(), 2u);
  EXPECT_DOUBLE_EQ(pattern[0], 7.4);
  const auto dashes = DashPolyline(Polyline{{0, 0}, {30, 0}, {30, 40}}, pattern, width);
  ASSERT_GE(dashes.size(), 6u);
  for (std::size_t i = 0; i + 1 < dashes.size(); ++i) {
    EXPECT_NEAR(Length(dashes[i]), 5.4, 1e-9);
    const double gap = std::hypot(dashes[i + 1].front().x - dashes[i].back().x,
                                  dashes[i + 1].front().y - dashes[i].back().y);
    if (dashes[i].back().y == 0 && dashes[i + 1].front().y == 0) {
      EXPECT_NEAR(gap, 5.2, 1e-9);
    }
  }
}

TEST(StrokeTest, DotsArePoints) {
  const double width = 2;
  const auto dots =
      DashPolyline(Polyline{{0, 0}, {50, 0}}, DashPattern(DashStyle::kDotted, width), width);
  // Dots every 2 * 1.0 + 2 * 1.65 = 5.3 px: at 0, 5.3, ..., 47.7.
  ASSERT_EQ(dots.size(), 10u);
  for (std::size_t i = 0; i < dots.size(); ++i) {
    EXPECT_NEAR(Length(dots[i]), 0, 1e-9);
    EXPECT_NEAR(dots[i].front().x, 5.3 * i, 1e-9);
  }
}

TEST(StrokeTest, SolidHasNoPattern) { EXPECT_TRUE(DashPattern(DashStyle::kSolid, 2).empty()); }

}  // namespace
}  // namespace blocksim::renderer
