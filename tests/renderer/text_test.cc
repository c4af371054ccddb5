#include "renderer/text.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/base/errors.h"
#include "renderer/font.h"
#include "renderer/render.h"

namespace blocksim::renderer {
namespace {

const TextExtent kExtent{40, 10, 3};

TEST(PenOriginTest, HorizontalAlignments) {
  const Point anchor{100, 50};
  EXPECT_DOUBLE_EQ(PenOrigin(kExtent, anchor, HAlign::kLeft, VAlign::kBaseline, false).x, 100);
  EXPECT_DOUBLE_EQ(PenOrigin(kExtent, anchor, HAlign::kCenter, VAlign::kBaseline, false).x, 80);
  EXPECT_DOUBLE_EQ(PenOrigin(kExtent, anchor, HAlign::kRight, VAlign::kBaseline, false).x, 60);
  // Top of the ink at the anchor: the baseline is the ascent lower.
  EXPECT_DOUBLE_EQ(PenOrigin(kExtent, anchor, HAlign::kLeft, VAlign::kTop, false).y, 60);
  EXPECT_DOUBLE_EQ(PenOrigin(kExtent, anchor, HAlign::kLeft, VAlign::kBottom, false).y, 47);
  // Ink from 10 above to 3 below the baseline: its middle is 3.5 above it.
  EXPECT_DOUBLE_EQ(PenOrigin(kExtent, anchor, HAlign::kLeft, VAlign::kCenter, false).y, 53.5);
}

TEST(PenOriginTest, VerticalTextReadsUpwards) {
  // Centred along its baseline on the anchor: the pen starts half the width below it.
  const Point pen = PenOrigin(kExtent, {100, 50}, HAlign::kCenter, VAlign::kBaseline, true);
  EXPECT_DOUBLE_EQ(pen.x, 100);
  EXPECT_DOUBLE_EQ(pen.y, 70);
  // The text's "up" is -x, so with the ink top at the anchor the baseline lies the ascent to
  // the right of it.
  EXPECT_DOUBLE_EQ(PenOrigin(kExtent, {100, 50}, HAlign::kLeft, VAlign::kTop, true).x, 110);
}

TEST(FontTest, MeasuresWithKerning) {
  const Font font(DefaultFontPath());
  // DejaVu Sans kerns "AV" tighter than A and V set apart.
  const double pair = font.Measure("AV", 20).width;
  const double apart = font.Measure("A", 20).width + font.Measure("V", 20).width;
  EXPECT_LT(pair, apart);
  // Digits have equal advances; ink sits above the baseline only.
  EXPECT_EQ(font.Measure("10", 16).width, font.Measure("88", 16).width);
  EXPECT_EQ(font.Measure("0", 16).descent, 0);
  EXPECT_GT(font.Measure("g", 16).descent, 0);
  // U+2212 decoded as one glyph, as wide as the plus sign (three unknown glyphs would not be).
  EXPECT_EQ(font.Measure("−", 16).width, font.Measure("+", 16).width);
}

TEST(FontTest, BitmapMatchesMeasurement) {
  const Font font(DefaultFontPath());
  const TextExtent extent = font.Measure("Speed", 24);
  const TextBitmap bitmap = font.Rasterize("Speed", 24);
  EXPECT_EQ(bitmap.baseline, extent.ascent);
  EXPECT_EQ(bitmap.height, extent.ascent + extent.descent);
  EXPECT_LE(bitmap.width, extent.width + 2);
  EXPECT_GT(*std::max_element(bitmap.coverage.begin(), bitmap.coverage.end()), 200);
}

TEST(FontTest, MissingFontNamesThePath) {
  try {
    Font font("/nonexistent/NoSuchFont.ttf");
    FAIL() << "expected an error";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("/nonexistent/NoSuchFont.ttf"), std::string::npos);
    EXPECT_NE(std::string(error.what()).find("font file not found"), std::string::npos);
  }
}

}  // namespace
}  // namespace blocksim::renderer
