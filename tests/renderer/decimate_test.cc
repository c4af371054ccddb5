#include "renderer/decimate.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace blocksim::renderer {
namespace {

double MinY(const std::vector<Point>& points) {
  return std::min_element(points.begin(), points.end(), [](Point a, Point b) { return a.y < b.y; })
      ->y;
}

double MaxY(const std::vector<Point>& points) {
  return std::max_element(points.begin(), points.end(), [](Point a, Point b) { return a.y < b.y; })
      ->y;
}

TEST(DecimateTest, SingleSamplePeakSurvives) {
  // 1e6 samples over 500 columns: 2000 samples per column, one of them a spike.
  std::vector<Point> points;
  for (int i = 0; i < 1000000; ++i) points.push_back({i * 500.0 / 1e6, std::sin(i * 1e-4)});
  points[123457].y = -139.6;
  points[800001].y = 50;
  const std::vector<Point> reduced = DecimateByColumn(points, 0, 500);
  EXPECT_EQ(MinY(reduced), -139.6);
  EXPECT_EQ(MaxY(reduced), 50);
  EXPECT_LE(reduced.size(), 4u * 500);
}

TEST(DecimateTest, EveryColumnKeepsItsExtremesInOrder) {
  std::vector<Point> points;
  for (int i = 0; i < 10000; ++i) points.push_back({i / 100.0, std::cos(i * 0.37) * i});
  const std::vector<Point> reduced = DecimateByColumn(points, 0, 100);
  std::map<int, std::vector<Point>> all, kept;
  for (Point p : points) all[static_cast<int>(std::floor(p.x))].push_back(p);
  for (Point p : reduced) kept[static_cast<int>(std::floor(p.x))].push_back(p);
  ASSERT_EQ(all.size(), kept.size());
  for (const auto& [column, column_points] : all) {
    const std::vector<Point>& k = kept[column];
    EXPECT_LE(k.size(), 4u);
    EXPECT_EQ(MinY(k), MinY(column_points));
    EXPECT_EQ(MaxY(k), MaxY(column_points));
    // The line enters and leaves the column where the full line does.
    EXPECT_EQ(k.front().y, column_points.front().y);
    EXPECT_EQ(k.back().y, column_points.back().y);
  }
  for (std::size_t i = 1; i < reduced.size(); ++i) EXPECT_GE(reduced[i].x, reduced[i - 1].x);
}

TEST(DecimateTest, ShortSeriesUnchanged) {
  const std::vector<Point> points = {{0.5, 1}, {1.5, 2}, {2.5, 0}};
  const std::vector<Point> reduced = DecimateByColumn(points, 0, 3);
  ASSERT_EQ(reduced.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(reduced[i].y, points[i].y);
}

TEST(DecimateTest, PointsOutsideThePlotShareOneColumnPerSide) {
  // 1000 samples left of the plot (x < 0) reduce to at most four; the last one, where the line
  // enters the plot, is kept.
  std::vector<Point> points;
  for (int i = 0; i < 1000; ++i) points.push_back({-1000.0 + i, static_cast<double>(i % 7)});
  points.push_back({5, 3});
  const std::vector<Point> reduced = DecimateByColumn(points, 0, 10);
  ASSERT_LE(reduced.size(), 5u);
  EXPECT_EQ(reduced[reduced.size() - 2].x, -1.0);
}

}  // namespace
}  // namespace blocksim::renderer
