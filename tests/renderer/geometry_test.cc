#include "renderer/geometry.h"

#include <gtest/gtest.h>

namespace blocksim::renderer {
namespace {

const Rect kBox{0, 0, 10, 10};

TEST(GeometryTest, ClipKeepsInsidePolylineWhole) {
  const Polyline line = {{1, 1}, {5, 5}, {9, 2}};
  const auto pieces = ClipPolyline(line, kBox);
  ASSERT_EQ(pieces.size(), 1u);
  EXPECT_EQ(pieces[0].size(), 3u);
}

TEST(GeometryTest, ClipCutsAtTheEdges) {
  // From (-10, 5) to (20, 5): the inside part runs from x = 0 to x = 10.
  const auto pieces = ClipPolyline(Polyline{{-10, 5}, {20, 5}}, kBox);
  ASSERT_EQ(pieces.size(), 1u);
  ASSERT_EQ(pieces[0].size(), 2u);
  EXPECT_DOUBLE_EQ(pieces[0][0].x, 0);
  EXPECT_DOUBLE_EQ(pieces[0][1].x, 10);
}

TEST(GeometryTest, LeavingAndReenteringMakesTwoPieces) {
  const auto pieces = ClipPolyline(Polyline{{2, 5}, {2, 50}, {8, 50}, {8, 5}}, kBox);
  ASSERT_EQ(pieces.size(), 2u);
  EXPECT_DOUBLE_EQ(pieces[0].back().y, 10);
  EXPECT_DOUBLE_EQ(pieces[1].front().y, 10);
}

TEST(GeometryTest, HugeCoordinatesClipToFiniteOnes) {
  const auto pieces = ClipPolyline(Polyline{{5, 5}, {5, 1e300}}, kBox);
  ASSERT_EQ(pieces.size(), 1u);
  EXPECT_DOUBLE_EQ(pieces[0][1].y, 10);
}

TEST(GeometryTest, SinglePointKeptOnlyInside) {
  EXPECT_EQ(ClipPolyline(Polyline{{3, 3}}, kBox).size(), 1u);
  EXPECT_TRUE(ClipPolyline(Polyline{{30, 3}}, kBox).empty());
}

TEST(GeometryTest, SegmentRectIntersection) {
  EXPECT_TRUE(SegmentIntersectsRect({-5, 5}, {15, 5}, kBox));  // passes through
  EXPECT_FALSE(SegmentIntersectsRect({-5, -1}, {15, -1}, kBox));
  EXPECT_FALSE(SegmentIntersectsRect({-5, 24}, {24, -5}, kBox.Inflated(-1)));  // misses a corner
  EXPECT_TRUE(SegmentIntersectsRect({-5, 10}, {10, -5}, kBox));
}

TEST(GeometryTest, OverlapArea) {
  EXPECT_DOUBLE_EQ(OverlapArea(kBox, {5, 5, 20, 20}), 25);
  EXPECT_DOUBLE_EQ(OverlapArea(kBox, {10, 0, 20, 10}), 0);
}

}  // namespace
}  // namespace blocksim::renderer
